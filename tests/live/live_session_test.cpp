// The live session's parts without a browser: the page's messages refused or taken at
// the edge, the fusion step's timing (asked, unprompted, a modality in progress), the
// session log read back after a kill, and the session's bank.
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "util/errors.h"
#include "config/experiment.h"
#include "live/live_delivery.h"
#include "live/live_session.h"
#include "live/page_message.h"
#include "live/session_bank.h"
#include "live/session_log.h"
#include "feedback/recording_bank.h"
#include "irl/wav.h"
#include "test_support.h"

namespace irl::live {
namespace {

using namespace std::chrono_literals;
const std::vector<std::string> kClasses = {"go_left", "go_right", "go_home", "grasp",
                                           "place",   "wipe",     "abort"};

std::string refusal(std::string_view text) {
  auto r = parse_page_message(text, kClasses);
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "";
}

TEST(PageMessage, RefusesWhatIsNotAKnownMessage) {
  EXPECT_EQ(refusal("not json"), "refused a message that is not JSON");
  EXPECT_EQ(refusal("[1,2]"), "refused a message that is not a JSON object with a 'type'");
  EXPECT_EQ(refusal(R"({"label":"go_left"})"),
            "refused a message that is not a JSON object with a 'type'");
  EXPECT_NE(refusal(R"({"type":"launch"})").find("unknown type 'launch'"), std::string::npos);
  EXPECT_NE(refusal(R"({"type":"advice","label":"fly"})").find("refused advice '\"fly\"'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"type":"advice","label":3})").find("not a class"), std::string::npos);
  EXPECT_NE(refusal(R"({"type":"pace","steps_per_second":0.2})").find("refused pace"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"type":"pace","steps_per_second":51})").find("refused pace"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"type":"correct","utterance":0,"label":"wipe"})").find("utterance"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"type":"correct","gesture":0,"label":"wipe"})").find("'gesture'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"type":"correct","gesture":"2","label":"wipe"})").find("'gesture'"),
            std::string::npos);
  // Both numbers: which recording is meant is unclear.
  EXPECT_NE(refusal(R"({"type":"correct","gesture":2,"utterance":2,"label":"wipe"})")
                .find("one of them"),
            std::string::npos);
  EXPECT_NE(refusal(std::string(5000, ' ')).find("5000 bytes"), std::string::npos);
  // Deeply nested text is refused by its size before it is parsed.
  EXPECT_NE(refusal(std::string(4097, '[')).find("4097 bytes"), std::string::npos);
}

TEST(PageMessage, TakesEveryKnownMessage) {
  auto advice = parse_page_message(R"({"type":"advice","label":"wipe"})", kClasses);
  ASSERT_TRUE(std::holds_alternative<PageMessage>(advice));
  EXPECT_EQ(std::get<KeyAdvice>(std::get<PageMessage>(advice)).label, 5);
  auto pace = parse_page_message(R"({"type":"pace","steps_per_second":0})", kClasses);
  EXPECT_EQ(std::get<SetPace>(std::get<PageMessage>(pace)).steps_per_second, 0);
  auto c = parse_page_message(R"({"type":"correct","utterance":4,"label":"go_right"})", kClasses);
  EXPECT_EQ(std::get<Correction>(std::get<PageMessage>(c)).recording, 4);
  EXPECT_EQ(std::get<Correction>(std::get<PageMessage>(c)).label, 1);
  EXPECT_FALSE(std::get<Correction>(std::get<PageMessage>(c)).gesture);
  auto g = parse_page_message(R"({"type":"correct","gesture":2,"label":"grasp"})", kClasses);
  EXPECT_EQ(std::get<Correction>(std::get<PageMessage>(g)).recording, 2);
  EXPECT_EQ(std::get<Correction>(std::get<PageMessage>(g)).label, 3);
  EXPECT_TRUE(std::get<Correction>(std::get<PageMessage>(g)).gesture);
  auto end = parse_page_message(R"({"type":"speech_end"})", kClasses);
  EXPECT_TRUE(std::holds_alternative<SpeechEnd>(std::get<PageMessage>(end)));
  auto step = parse_page_message(R"({"type":"step"})", kClasses);
  EXPECT_EQ(std::get<Control>(std::get<PageMessage>(step)), Control::step);
}

/// The most confident modality's label and confidence: enough to see what was fused.
class MostConfident final : public Integration {
 public:
  Prediction integrate(std::span<const Prediction> m) const override {
    Prediction best;
    for (const auto& p : m)
      if (p.label != kNoLabel && p.confidence > best.confidence) best = p;
    return best;
  }
};

struct Fusion {
  explicit Fusion(LiveTiming timing)
      : delivery({"speech", "keyboard"}, std::make_unique<MostConfident>(), 0.25, timing,
                 listener()) {}
  LiveDelivery::Listener listener() {
    LiveDelivery::Listener l;
    l.asking = [this](double) { ++asked; };
    l.fused = [this](const AdviceRecord&) { ++fused; };
    return l;
  }
  int asked = 0, fused = 0;
  LiveDelivery delivery;
  Rng rng{1};
};

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(LiveDelivery, AskedWithoutAdviceWaitsTheWindowThenGivesNothing) {
  Fusion f({0.15, 0.5});
  Prediction p{3, 1};
  const double waited = seconds_of([&] { p = f.delivery.deliver(0, f.rng); });
  EXPECT_EQ(p.label, kNoLabel);
  EXPECT_EQ(p.confidence, 0);
  EXPECT_GE(waited, 0.14);
  EXPECT_LT(waited, 1.0);
  EXPECT_EQ(f.asked, 1);
  EXPECT_EQ(f.fused, 0);
  EXPECT_TRUE(f.delivery.last().asked);
}

// At full pace the window shrinks while nobody answers (docs/live.md, "Advice, in
// time"): three full windows, then halves down to 0.25 s; advice restores it. At
// another pace it never shrinks.
TEST(LiveDelivery, AtFullPaceTheWindowShrinksWhileNobodyAnswers) {
  Fusion f({1.0, 0.2});
  EXPECT_EQ(f.delivery.window(), 1.0);
  f.delivery.set_full_pace(true);
  std::vector<double> windows;
  for (int i = 0; i < 7; ++i) {
    windows.push_back(f.delivery.window());
    const double waited = seconds_of([&] { (void)f.delivery.deliver(0, f.rng); });  // nobody answers
    EXPECT_GE(waited, windows.back() - 0.01) << "ask " << i;
    EXPECT_LT(waited, windows.back() + 0.5) << "ask " << i;
  }
  EXPECT_EQ(windows, (std::vector<double>{1.0, 1.0, 1.0, 0.5, 0.25, 0.25, 0.25}));
  EXPECT_EQ(f.asked, 7);
  f.delivery.set_full_pace(false);
  EXPECT_EQ(f.delivery.window(), 1.0) << "another pace waits the whole window";
  f.delivery.set_full_pace(true);
  EXPECT_EQ(f.delivery.window(), 1.0) << "the count starts again";
  for (int i = 0; i < 4; ++i) (void)f.delivery.deliver(0, f.rng);
  EXPECT_EQ(f.delivery.window(), 0.25);
  f.delivery.deliver_modality(1, {{2, 1.0}, -1, "key"});
  Prediction advice;
  EXPECT_TRUE(f.delivery.volunteered(advice));  // advice, even unprompted, restores it
  EXPECT_EQ(f.delivery.window(), 1.0);
}

TEST(LiveDelivery, AKeyWhileAskingDecidesAtOnce) {
  Fusion f({5.0, 1.0});
  std::thread person([&] {
    std::this_thread::sleep_for(50ms);
    f.delivery.deliver_modality(1, {{4, 1.0}, -1, "key"});
  });
  Prediction p;
  const double waited = seconds_of([&] { p = f.delivery.deliver(0, f.rng); });
  person.join();
  EXPECT_EQ(p.label, 4);
  EXPECT_LT(waited, 1.0);  // not the 5 s window
  const AdviceRecord r = f.delivery.last();
  EXPECT_TRUE(r.asked);
  EXPECT_EQ(r.modalities[1].prediction.label, 4);
  EXPECT_EQ(r.modalities[0].prediction.label, kNoLabel);
  EXPECT_LT(r.latency, 0.1);
  EXPECT_EQ(f.fused, 1);
}

TEST(LiveDelivery, UnpromptedAdviceIsKeptForTheNextDecisionOnly) {
  Fusion f({1.0, 1.0});
  Prediction p;
  EXPECT_FALSE(f.delivery.volunteered(p));
  f.delivery.deliver_modality(1, {{2, 1.0}, -1, "key"});
  f.delivery.deliver_modality(1, {{6, 1.0}, -1, "key"});  // newer replaces older
  ASSERT_TRUE(f.delivery.volunteered(p));
  EXPECT_EQ(p.label, 6);
  EXPECT_FALSE(f.delivery.last().asked);
  EXPECT_FALSE(f.delivery.volunteered(p));  // used up
}

TEST(LiveDelivery, WaitsForAModalityInProgressThenFusesBoth) {
  Fusion f({3.0, 2.0});
  f.delivery.begin(0);  // the person started speaking
  f.delivery.deliver_modality(1, {{1, 0.5}, -1, "key"});
  std::thread recogniser([&] {
    std::this_thread::sleep_for(100ms);
    f.delivery.deliver_modality(0, {{3, 0.9}, 7, "grasp it"});
  });
  Prediction p;
  const double waited = seconds_of([&] { p = f.delivery.deliver(0, f.rng); });
  recogniser.join();
  EXPECT_EQ(p.label, 3);  // the speech, more confident, arrived and was fused
  EXPECT_GE(waited, 0.09);
  EXPECT_LT(waited, 1.5);
  EXPECT_EQ(f.delivery.last().modalities[0].recording, 7);
}

TEST(LiveDelivery, AModalityThatNeverDeliversIsWaitedForOnlyTheFusionWindow) {
  Fusion f({3.0, 0.2});
  f.delivery.begin(0);
  Prediction p;
  // Timed from the key, where the fusion window starts (timed from deliver alone, a
  // thread preempted between the two would see a shorter wait).
  const double waited = seconds_of([&] {
    f.delivery.deliver_modality(1, {{1, 1.0}, -1, "key"});
    p = f.delivery.deliver(0, f.rng);
  });
  EXPECT_EQ(p.label, 1);
  EXPECT_GE(waited, 0.15);
  EXPECT_LT(waited, 1.0);
}

TEST(LiveDelivery, PausedTheWindowStandsStillUntilOneStepReleasesIt) {
  Fusion f({0.1, 0.1});
  f.delivery.set_paused(true);
  // One Step, pressed again until it is taken: a release before the question is asked
  // (this thread started late) is ignored, by design (below).
  std::atomic<bool> answered{false};
  std::thread person([&] {
    std::this_thread::sleep_for(400ms);
    while (!answered) {
      f.delivery.release();
      std::this_thread::sleep_for(20ms);
    }
  });
  Prediction p{2, 1};
  const double waited = seconds_of([&] { p = f.delivery.deliver(0, f.rng); });
  answered = true;
  person.join();
  EXPECT_EQ(p.label, kNoLabel);
  EXPECT_GE(waited, 0.35);  // not the 0.1 s window
  EXPECT_LT(waited, 2.0);
  // A release when nobody is asked does not cut the next question short.
  f.delivery.release();
  f.delivery.set_paused(false);
  const double next = seconds_of([&] { (void)f.delivery.deliver(0, f.rng); });
  EXPECT_GE(next, 0.09);
}

TEST(LiveDelivery, NotWaitingReturnsAtOnce) {
  Fusion f({10.0, 10.0});
  f.delivery.set_waiting(false);
  const double waited = seconds_of([&] { (void)f.delivery.deliver(0, f.rng); });
  EXPECT_LT(waited, 0.5);
}

TEST(SessionLog, APartialLastLineAndAnUnfinishedEpisodeAreDropped) {
  const auto dir = test::temp_dir("live_log");
  const auto file = dir / "log.jsonl";
  {
    SessionLog log(file);
    log.write({{"type", "session"}, {"learning_config", "abc"}});
    log.write({{"type", "step"}, {"state", 0}, {"action", 1}, {"reward", -0.01},
               {"terminal", false}, {"next", 2}, {"next_action", 3}});
    log.write({{"type", "step"}, {"state", 2}, {"action", 3}, {"reward", 1.0},
               {"terminal", true}});
    log.write({{"type", "episode"}, {"return", 0.99}, {"random", random_state_json({})}});
    log.write({{"type", "step"}, {"state", 0}, {"action", 6}, {"reward", -1.0},
               {"terminal", true}});  // an episode that never finished
  }
  const std::string whole = test::read_file(file);
  test::write_file(file, whole + R"({"type":"step","sta)");
  const SessionHistory h = read_session_log(file);
  EXPECT_EQ(h.learning_config, "abc");
  ASSERT_EQ(h.episodes.size(), 1u);
  ASSERT_EQ(h.episodes[0].experiences.size(), 2u);
  EXPECT_EQ(h.episodes[0].experiences[0].next_action, 3);
  EXPECT_TRUE(h.episodes[0].experiences[1].terminal);
  EXPECT_EQ(h.unfinished_steps, 1);
  EXPECT_TRUE(h.partial_line);
  EXPECT_EQ(h.complete_bytes, whole.size());
}

TEST(SessionLog, ADamagedLineInTheMiddleNamesFileAndLine) {
  const auto dir = test::temp_dir("live_log_bad");
  test::write_file(dir / "log.jsonl", "{\"type\":\"session\"}\nnot json\n{\"type\":\"step\"}\n");
  try {
    read_session_log(dir / "log.jsonl");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("log.jsonl:2: not a session log line"),
              std::string::npos)
        << e.what();
  }
}

std::vector<unsigned char> wav(int rate, int bits, double seconds) {
  const auto samples = static_cast<std::uint32_t>(rate * seconds);
  const std::uint32_t data = samples * static_cast<std::uint32_t>(bits / 8);
  std::vector<unsigned char> out;
  auto put = [&](std::uint32_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  for (char c : std::string("RIFF")) out.push_back(static_cast<unsigned char>(c));
  put(36 + data, 4);
  for (char c : std::string("WAVEfmt ")) out.push_back(static_cast<unsigned char>(c));
  put(16, 4);
  put(1, 2);
  put(1, 2);
  put(static_cast<std::uint32_t>(rate), 4);
  put(static_cast<std::uint32_t>(rate * bits / 8), 4);
  put(static_cast<std::uint32_t>(bits / 8), 2);
  put(static_cast<std::uint32_t>(bits), 2);
  for (char c : std::string("data")) out.push_back(static_cast<unsigned char>(c));
  put(data, 4);
  for (std::uint32_t i = 0; i < data; ++i) out.push_back(static_cast<unsigned char>(i * 7));
  return out;
}

TEST(SessionBank, SavesTheBytesSentAndWritesAManifestThatLoadsAsABank) {
  const auto dir = test::temp_dir("live_bank");
  SessionBank bank(dir, "person", kClasses);
  std::filesystem::path file;
  const auto a = wav(16000, 16, 1.0), b = wav(16000, 16, 0.5);
  EXPECT_EQ(bank.add(a, file), 1);
  EXPECT_EQ(test::read_file(file), std::string(a.begin(), a.end()));
  EXPECT_EQ(bank.add(b, file), 2);
  bank.recognized(1, {0, 0.8});          // heard go_left
  bank.recognized(2, {kNoLabel, 0.0});   // heard nothing: not listed until corrected
  Bank read = read_bank(dir / "manifest.csv", kClasses);
  ASSERT_EQ(read.recordings.size(), 1u);
  EXPECT_EQ(read.recordings[0].label, 0);
  EXPECT_TRUE(read.recordings[0].test);
  EXPECT_TRUE(bank.correct(1, 1));  // meant go_right
  EXPECT_TRUE(bank.correct(2, 5));
  EXPECT_FALSE(bank.correct(3, 5));
  read = read_bank(dir / "manifest.csv", kClasses);
  ASSERT_EQ(read.recordings.size(), 2u);
  EXPECT_EQ(read.recordings[0].label, 1);
  EXPECT_EQ(read.recordings[1].label, 5);
  // What a page that reloads is shown: every recording, heard and meant.
  const auto shown = bank.recordings();
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_EQ(shown[0].id, 1);
  EXPECT_EQ(shown[0].heard.label, 0);
  EXPECT_DOUBLE_EQ(shown[0].heard.confidence, 0.8);
  EXPECT_EQ(shown[0].label, 1);
  EXPECT_TRUE(shown[0].corrected);
  EXPECT_EQ(shown[1].id, 2);
  EXPECT_EQ(shown[1].heard.label, kNoLabel);
  EXPECT_EQ(shown[1].label, 5);
  // A resumed session reads its bank back and numbers on, and shows what it held.
  SessionBank again(dir, "person", kClasses);
  EXPECT_EQ(again.size(), 2);
  const auto resumed = again.recordings();
  ASSERT_EQ(resumed.size(), 2u);
  EXPECT_EQ(resumed[0].heard.label, 0);
  EXPECT_EQ(resumed[0].label, 1);
  EXPECT_TRUE(resumed[0].corrected);
  EXPECT_EQ(resumed[1].label, 5);
  EXPECT_EQ(again.add(a, file), 3);
}

// 200 utterances sent at once (a page gone wrong, or another program with the token):
// the first ten are stored, then two a second; each refusal says why.
TEST(SessionBank, StoresNoMoreRecordingsThanAPersonSpeaks) {
  const auto dir = test::temp_dir("live_bank_rate");
  SessionBank bank(dir, "person", kClasses);
  std::filesystem::path file;
  const auto short_one = wav(16000, 16, 0.2);
  const auto start = std::chrono::steady_clock::now();
  int stored = 0, refused = 0;
  for (int i = 0; i < 200; ++i) {
    try {
      bank.add(short_one, file);
      ++stored;
    } catch (const std::invalid_argument& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("this one was not stored"), std::string::npos) << e.what();
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(stored, 10);
  EXPECT_LE(stored, 10 + static_cast<int>(2 * seconds) + 1) << seconds << " s";
  EXPECT_EQ(stored + refused, 200);
  EXPECT_EQ(bank.size(), stored);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  EXPECT_NO_THROW(bank.add(short_one, file));  // the rate refills
  EXPECT_NO_THROW(bank.add(short_one, file));
}

TEST(SessionBank, RefusesRecordingsTheRecognisersCannotTake) {
  const auto dir = test::temp_dir("live_bank_bad");
  SessionBank bank(dir, "person", kClasses);
  std::filesystem::path file;
  const auto eight_bit = wav(16000, 8, 1.0), long_one = wav(16000, 16, 31.0),
             wrong_rate = wav(44100, 16, 1.0), empty = wav(16000, 16, 0.0);
  auto message = [&](const std::vector<unsigned char>& w) {
    try {
      bank.add(w, file);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(eight_bit).find("8-bit samples, expected 16-bit"), std::string::npos);
  EXPECT_NE(message(long_one).find("lasts 31.0 s; at most 30 s"), std::string::npos);
  EXPECT_NE(message(wrong_rate).find("44100 Hz"), std::string::npos);
  EXPECT_NE(message(empty).find("no samples"), std::string::npos);
  const std::vector<unsigned char> junk = {'h', 'i'};
  EXPECT_NE(message(junk).find("not a WAV"), std::string::npos);
  EXPECT_EQ(bank.size(), 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "utterances" / "0001.wav"));
}

/// A live experiment whose one modality is keys, written to DIR/e.yaml and loaded;
/// `run` and `live` are those sections as YAML flow mappings.
Experiment keys_experiment(const std::filesystem::path& dir, const std::string& run,
                           const std::string& live) {
  test::write_file(dir / "e.yaml", "name: t\n"
                                   "environment: {plugin: cleaning_table}\n"
                                   "learner: {plugin: sarsa}\n"
                                   "trainer: {plugin: oracle}\n"
                                   "run: " + run + "\n"
                                   "feedback:\n"
                                   "  delivery: live\n"
                                   "  integration: {plugin: cruz2018}\n"
                                   "  theta_min: 0.25\n"
                                   "  modalities:\n"
                                   "    keyboard: {source: keys}\n"
                                   "live: " + live + "\n");
  return load_experiment(dir / "e.yaml", {}, test::built_plugins());
}

// The page is told what became of advice: an ask nobody answers decides with the note
// "nobody answered" (not "below theta_min"), and advice taken has no note.
TEST(LiveSession, ADecisionSaysWhenNobodyAnswered) {
  const auto dir = test::temp_dir("live_nobody");
  const Experiment e = keys_experiment(dir, "{agents: 1, episodes: 1, max_steps: 4}",
                                       "{ask: always, advice_window: 2, fusion_window: 0.1, pace: 0}");
  std::filesystem::create_directories(dir / "session");
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<nlohmann::json> decisions;
  int asks = 0;
  Outbox outbox;
  outbox.text = [&](int, std::string text) {
    const auto m = nlohmann::json::parse(text);
    std::lock_guard lock(mutex);
    if (m.value("type", "") == "decision") decisions.push_back(m);
    if (m.value("type", "") == "ask") ++asks;
    changed.notify_all();
  };
  LiveSession session(e, e.points[0], {.dir = dir / "session", .name = "t", .wait_for_page = false},
                      outbox);
  std::thread agent([&] { session.run(); });
  {
    // The first ask goes unanswered; the second gets a key.
    std::unique_lock lock(mutex);
    ASSERT_TRUE(changed.wait_for(lock, 20s, [&] { return asks >= 2; }));
  }
  session.on_message(1, false, R"({"type":"advice","label":"go_home"})");
  {
    std::unique_lock lock(mutex);
    changed.wait_for(lock, 20s, [&] { return decisions.size() >= 2; });
  }
  session.stop();
  agent.join();
  std::lock_guard lock(mutex);
  ASSERT_GE(decisions.size(), 2u);
  EXPECT_EQ(decisions[0]["advised"], false);
  EXPECT_EQ(decisions[0]["advice_note"], "nobody answered") << decisions[0].dump();
  EXPECT_EQ(decisions[1]["advised"], true) << decisions[1].dump();
  EXPECT_EQ(decisions[1]["advice_note"], "") << decisions[1].dump();
}

// A page that connects later, or reloads, is told where the agent is: hello holds the
// last decision and step (at pace 50 every one is sent, so they are the last sent), and
// the session's recordings (none with keys alone).
TEST(LiveSession, HelloShowsALatePageTheLastDecisionAndStep) {
  const auto dir = test::temp_dir("live_late_page");
  const Experiment e = keys_experiment(dir, "{agents: 1, episodes: 2, max_steps: 3}",
                                       "{ask: probability, advice_window: 0.05, fusion_window: 0.01, pace: 50}");
  std::filesystem::create_directories(dir / "session");
  std::mutex mutex;
  std::vector<nlohmann::json> to_late_page, decisions, steps;
  Outbox outbox;
  outbox.text = [&](int client, std::string text) {
    const auto m = nlohmann::json::parse(text);
    std::lock_guard lock(mutex);
    if (client == 7) to_late_page.push_back(m);
    if (m.value("type", "") == "decision") decisions.push_back(m);
    if (m.value("type", "") == "step") steps.push_back(m);
  };
  LiveSession session(e, e.points[0], {.dir = dir / "session", .name = "t", .wait_for_page = false},
                      outbox);
  session.run();
  session.on_open(7);
  std::lock_guard lock(mutex);
  ASSERT_EQ(to_late_page.size(), 1u);
  const nlohmann::json& hello = to_late_page[0];
  EXPECT_EQ(hello["type"], "hello");
  ASSERT_TRUE(hello.contains("last_decision")) << hello.dump();
  ASSERT_TRUE(hello.contains("last_step")) << hello.dump();
  ASSERT_FALSE(decisions.empty());
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(hello["last_decision"], decisions.back());
  EXPECT_EQ(hello["last_step"], steps.back());
  EXPECT_EQ(hello["last_step"]["episode"], 2);
  EXPECT_EQ(hello["recordings"], nlohmann::json::array());
  EXPECT_DOUBLE_EQ(hello["vad_end"].get<double>(), 0.7);  // live.vad_end's default
  // And what the task is, in the environment's words, with its reward parameters.
  EXPECT_EQ(hello["task"]["environment"], "cleaning_table");
  EXPECT_NE(hello["task"]["text"].get<std::string>().find("goblet"), std::string::npos);
  bool reward_final = false;
  for (const auto& p : hello["task"]["params"])
    if (p["name"] == "reward_final") reward_final = p["value"] == "1" && !p["doc"].get<std::string>().empty();
  EXPECT_TRUE(reward_final) << hello["task"].dump();
}

// At full pace (pace 0) the pages are sent at most one step in 33 ms, but a decision
// the agent asked about always reaches them: a person who answers at once (here the
// answer goes back as soon as the ask is seen) is waiting to see what came of it. (A
// page that answered within 33 ms of the previous step's message never saw its
// decision: Live.Keyboard timed out so in a CI run.)
TEST(LiveSession, EveryAskedDecisionReachesThePagesAtFullPace) {
  const auto dir = test::temp_dir("live_full_pace");
  const Experiment e = keys_experiment(dir, "{agents: 1, episodes: 2, max_steps: 25}",
                                       "{ask: always, advice_window: 10, fusion_window: 1.0, pace: 0}");
  ASSERT_EQ(e.points.size(), 1u);
  std::filesystem::create_directories(dir / "session");
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<nlohmann::json> asks;
  std::set<std::pair<int, int>> asked, decided;
  Outbox outbox;
  outbox.text = [&](int, std::string text) {
    const auto m = nlohmann::json::parse(text);
    const auto type = m.value("type", "");
    if (type != "ask" && type != "decision") return;
    std::lock_guard lock(mutex);
    const std::pair<int, int> at{m["episode"].get<int>(), m["step"].get<int>()};
    if (type == "ask") {
      asks.push_back(m);
      asked.insert(at);
    } else {
      decided.insert(at);
    }
    changed.notify_all();
  };
  LiveSession session(e, e.points[0], {.dir = dir / "session", .name = "t", .wait_for_page = false},
                      outbox);
  bool finished = false;
  std::thread agent([&] {
    session.run();
    std::lock_guard lock(mutex);
    finished = true;
    changed.notify_all();
  });
  const auto end = std::chrono::steady_clock::now() + 60s;
  int answered = 0;
  for (;;) {
    std::unique_lock lock(mutex);
    if (!changed.wait_until(lock, end, [&] { return !asks.empty() || finished; })) break;
    if (asks.empty()) break;
    asks.pop_front();
    lock.unlock();
    session.on_message(1, false, R"({"type":"advice","label":"go_home"})");
    ++answered;
  }
  session.stop();
  agent.join();
  EXPECT_EQ(session.episodes_done(), 2);
  EXPECT_GT(answered, 10);
  std::lock_guard lock(mutex);
  // The ask after a truncated episode's last step (step 26 of 25) chooses the action
  // SARSA bootstraps on, which is never executed: no decision is shown for it.
  for (const auto& at : asked) {
    if (at.second > 25) continue;
    EXPECT_TRUE(decided.count(at)) << "no decision sent for the ask at episode " << at.first
                                   << " step " << at.second;
  }
}

}  // namespace
}  // namespace irl::live

namespace irl::live {
namespace {

/// What a session sends to the pages, by message type, for tests that wait on it.
struct Inbox {
  std::mutex mutex;
  std::condition_variable changed;
  std::map<std::string, std::vector<nlohmann::json>> of;  ///< by type
  Outbox outbox() {
    Outbox o;
    o.text = [this](int, std::string text) {
      auto m = nlohmann::json::parse(text);
      std::lock_guard lock(mutex);
      of[m.value("type", "")].push_back(std::move(m));
      changed.notify_all();
    };
    return o;
  }
};

/// A live experiment whose one modality is the microphone, recognised by `recognizer`
/// (a YAML flow mapping), written to DIR/e.yaml and loaded.
Experiment microphone_experiment(const std::filesystem::path& dir, const std::string& recognizer) {
  test::write_file(dir / "e.yaml", "name: t\n"
                                   "environment: {plugin: cleaning_table}\n"
                                   "learner: {plugin: sarsa}\n"
                                   "trainer: {plugin: oracle}\n"
                                   "run: {agents: 1, episodes: 1, max_steps: 2}\n"
                                   "feedback:\n"
                                   "  delivery: live\n"
                                   "  integration: {plugin: unimodal}\n"
                                   "  theta_min: 0.25\n"
                                   "  modalities:\n"
                                   "    speech: {source: microphone, recognizer: " + recognizer + "}\n"
                                   "live: {ask: probability}\n");
  return load_experiment(dir / "e.yaml", {}, test::built_plugins());
}

// Speech decoded while it is spoken: the page's audio in blocks ("PCM " and 16-bit
// samples) between speech_begin and speech_end reaches the recogniser's stream; the
// utterance is saved as the WAV of exactly those samples, recognised, and its
// prediction sent. Blocks that are no samples, blocks for a recogniser without a
// stream and speech_end without one are refused by name.
TEST(LiveSession, AStreamedUtteranceIsSavedAsItsSamplesAndRecognised) {
  const auto dir = test::temp_dir("live_stream");
  const Experiment e = microphone_experiment(dir, "{plugin: speech_grammar}");
  std::filesystem::create_directories(dir / "session");
  Inbox inbox;
  auto& mutex = inbox.mutex;
  auto& changed = inbox.changed;
  auto& predictions = inbox.of["prediction"];
  auto& errors = inbox.of["error"];
  auto& hellos = inbox.of["hello"];
  LiveSession session(e, e.points[0], {.dir = dir / "session", .name = "t", .wait_for_page = false},
                      inbox.outbox());
  session.on_open(1);
  // 0.6 s of a 300 Hz tone in three blocks, as the page sends them.
  std::vector<std::int16_t> samples(9600);
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i] = static_cast<std::int16_t>(6000 * std::sin(2 * M_PI * 300.0 * static_cast<double>(i) / 16000));
  const auto block = [&](std::size_t from, std::size_t to) {
    std::string b = "PCM ";
    for (std::size_t i = from; i < to; ++i) {
      b.push_back(static_cast<char>(samples[i] & 0xff));
      b.push_back(static_cast<char>((samples[i] >> 8) & 0xff));
    }
    return b;
  };
  session.on_message(1, false, R"({"type":"speech_begin"})");
  session.on_message(1, true, block(0, 3200));
  session.on_message(1, true, block(3200, 6400));
  session.on_message(1, true, "PCM abc");  // an odd number of bytes: refused, nothing lost
  session.on_message(2, true, block(0, 320));  // another page: refused, nothing mixed in
  session.on_message(1, true, block(6400, 9600));
  session.on_message(1, false, R"({"type":"speech_end"})");
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(changed.wait_for(lock, 20s, [&] { return !predictions.empty(); }));
    ASSERT_EQ(hellos.size(), 1u);
    EXPECT_EQ(hellos[0]["speech_stream"], true);
    EXPECT_EQ(predictions[0]["utterance"], 1);
    EXPECT_EQ(predictions[0]["modality"], "speech");
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0]["message"].get<std::string>().find("refused an audio block of 3 bytes"),
              std::string::npos)
        << errors[0].dump();
    EXPECT_NE(errors[1]["message"].get<std::string>().find("another page's utterance"),
              std::string::npos)
        << errors[1].dump();
  }
  const std::string saved = test::read_file(dir / "session" / "utterances" / "0001.wav");
  EXPECT_EQ(saved, wav_bytes(samples));
  session.on_message(1, false, R"({"type":"speech_end"})");
  session.on_message(1, true, block(0, 320));
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(changed.wait_for(lock, 5s, [&] { return errors.size() >= 4; }));
    EXPECT_NE(errors[2]["message"].get<std::string>().find("no utterance began"), std::string::npos);
    EXPECT_NE(errors[3]["message"].get<std::string>().find("no utterance began"), std::string::npos);
  }
  session.stop();
}

// Enrolment: the person's recordings made while the page asks for a class are takes of
// that class (the train split, not advice: no fusion waits for them), and at enrol_done
// the microphone's recogniser is trained on them (speech_docks with adapt: templates
// learns the phonetic strings heard for each class) and recognises what follows. "The
// person" is one test speaker of a bank made with --takes 8 (takes 0-3 enrolled, 4 and
// 5 said before and after). IRL_ENROL_CLASSES=all measures on every class and takes 4-7
// (docs/live.md, "Enrolment" gives the figures).
TEST(LiveSession, EnrolledTakesTrainTheRecogniserThatHearsTheRest) {
  const auto dir = test::temp_dir("live_enrol");
  const char* all = std::getenv("IRL_ENROL_CLASSES");
  const bool every = all && std::string(all) == "all";
  const std::string classes = every ? "" : " --classes go_left,go_right";
  const auto bank_dir = dir / "bank";
  const std::string command = test::source_path("tools/make_speech_bank").string() +
                              " --speakers 2 --train-speakers 1 --takes 8 --snr inf" + classes +
                              " --out " + bank_dir.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Experiment e =
      microphone_experiment(dir, "{plugin: speech_docks, adapt: templates, adapt_dir: \"\"}");
  std::vector<std::string> names;
  const auto env = test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  for (int a = 0; a < env->num_actions(); ++a) names.emplace_back(env->action_name(a));
  const Bank bank = read_bank(bank_dir / "manifest.csv", names);
  std::vector<Recording> enrol, said;
  for (const auto& r : bank.recordings)
    if (r.test && (every || r.take < 6)) (r.take < 4 ? enrol : said).push_back(r);
  ASSERT_FALSE(enrol.empty());

  std::filesystem::create_directories(dir / "session");
  Inbox inbox;
  auto& mutex = inbox.mutex;
  auto& changed = inbox.changed;
  auto& predictions = inbox.of["prediction"];
  auto& enrolled = inbox.of["enrolled"];
  auto& trained = inbox.of["enrol_trained"];
  auto& errors = inbox.of["error"];
  LiveSession session(e, e.points[0], {.dir = dir / "session", .name = "person", .wait_for_page = false},
                      inbox.outbox());
  // Sends one recording as the page does and waits for its prediction (paced under the
  // bank's rate limit of two recordings a second).
  int sent = 0;
  const auto say = [&](const Recording& r) {
    std::size_t before;
    {
      std::lock_guard lock(mutex);
      before = predictions.size();
    }
    session.on_message(1, true, test::read_file(r.file));
    std::unique_lock lock(mutex);
    EXPECT_TRUE(changed.wait_for(lock, 20s, [&] { return predictions.size() > before || !errors.empty(); }));
    EXPECT_TRUE(errors.empty()) << errors.front().dump();
    // The bank's burst of 10 used up, two a second.
    if (++sent >= 9) std::this_thread::sleep_for(std::chrono::milliseconds(510));
    return predictions.empty() ? nlohmann::json() : predictions.back();
  };
  const auto right = [&](const Recording& r, const nlohmann::json& p) {
    return p["label"].is_string() && p["label"] == names[static_cast<std::size_t>(r.label)];
  };
  int before = 0, after = 0;
  for (const auto& r : said) before += right(r, say(r));
  for (const auto& r : enrol) {
    session.on_message(1, false, nlohmann::json{{"type", "enrol"}, {"source", "microphone"},
                                                {"label", names[static_cast<std::size_t>(r.label)]}}.dump());
    say(r);
  }
  session.on_message(1, false, R"({"type":"enrol_done","source":"microphone"})");
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(changed.wait_for(lock, 60s, [&] { return !trained.empty() || !errors.empty(); }));
    ASSERT_TRUE(errors.empty()) << errors.front().dump();
    EXPECT_EQ(trained[0]["takes"], enrol.size());
    ASSERT_EQ(enrolled.size(), enrol.size());
    EXPECT_EQ(enrolled[0]["label"], names[static_cast<std::size_t>(enrol[0].label)]);
    EXPECT_EQ(enrolled[0]["takes"], 1);
  }
  int templates = 0;
  for (const auto& r : said) {
    const auto p = say(r);
    after += right(r, p);
    templates += p["detail"].get<std::string>().find("template") != std::string::npos;
  }
  std::cout << fmt::format("[ enrolment ] {} test utterances of the enrolled speaker: {} right "
                           "before enrolment, {} after ({} takes enrolled; {} answered by a "
                           "template)\n",
                           said.size(), before, after, enrol.size(), templates);
  // The session's bank: the enrolled takes are the train split, the rest the test split.
  const Bank session_bank = read_bank(dir / "session" / "manifest.csv", names);
  int train = 0;
  for (const auto& r : session_bank.recordings) train += !r.test;
  EXPECT_EQ(train, static_cast<int>(enrol.size()));
  // An enrolled take said again is heard as it was when enrolled: the recogniser now is
  // the one that learned it (its template).
  const auto again = say(enrol.front());
  EXPECT_NE(again["detail"].get<std::string>().find("template"), std::string::npos) << again.dump();
  EXPECT_EQ(again["label"], names[static_cast<std::size_t>(enrol.front().label)]) << again.dump();
  session.stop();
}

}  // namespace
}  // namespace irl::live
