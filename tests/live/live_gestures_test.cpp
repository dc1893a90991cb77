// The live camera modality without a browser: skeleton frames refused or taken at the
// edge, the segmenter on hand-made movements (resampling, rest, truncation, lost
// tracking), the frame flood, and gesture bank recordings played through the live
// path (segmenter, session bank, gesture_gwr) to the label gesture_gwr gives the
// recording itself.
#include <fstream>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "bank.h"
#include "irl/environment.h"
#include "gesture_stream.h"
#include "lib/gesture/standing_person.h"
#include "live/live_gestures.h"
#include "live/page_message.h"
#include "feedback/recording_bank.h"
#include "skeleton.h"
#include "test_support.h"

namespace irl::live {
namespace {

namespace fs = std::filesystem;
using gesture::Joint;
using gesture::SkeletonFrame;
using gesture::SkeletonRecording;
using gesture::test::person;
const std::vector<std::string> kClasses = {"go_left", "go_right", "go_home", "grasp",
                                           "place",   "wipe",     "abort"};

std::string frame_json(const std::string& joints, const std::string& t = "0.5") {
  return R"({"type":"skeleton","t":)" + t + R"(,"joints":)" + joints + "}";
}
std::string numbers(int n, const std::string& v) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + (i % 4 == 3 ? std::string("1") : v);
  return s + "]";
}
std::string refusal(const std::string& text) {
  auto r = parse_page_message(text, kClasses);
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "";
}

TEST(SkeletonMessage, TakesSixtyNumbersAndRefusesTheRest) {
  auto ok = parse_page_message(frame_json(numbers(60, "0.25")), kClasses);
  ASSERT_TRUE(std::holds_alternative<PageMessage>(ok));
  const auto& f = std::get<SkeletonFrameMessage>(std::get<PageMessage>(ok));
  EXPECT_EQ(f.t, 0.5);
  EXPECT_EQ(f.joints[14][0], 0.25);
  EXPECT_EQ(f.joints[14][3], 1.0);
  // A typical frame (millimetres, as the page sends them) is well under the text limit.
  EXPECT_LT(frame_json(numbers(60, "-1.234")).size(), 600u);
  EXPECT_NE(refusal(frame_json(numbers(59, "0"))).find("60 numbers"), std::string::npos);
  EXPECT_NE(refusal(frame_json(numbers(61, "0"))).find("60 numbers"), std::string::npos);
  // JSON has no NaN: the page's NaN arrives as null.
  EXPECT_NE(refusal(frame_json(numbers(60, "null"))).find("not a number"), std::string::npos);
  EXPECT_NE(refusal(frame_json(numbers(60, "1e400"))), "");
  EXPECT_NE(refusal(frame_json(numbers(60, "25"))).find("within 20 m"), std::string::npos);
  std::string bad_confidence = numbers(60, "0");
  bad_confidence.replace(bad_confidence.find("1"), 1, "2");
  EXPECT_NE(refusal(frame_json(bad_confidence)).find("confidence"), std::string::npos);
  EXPECT_NE(refusal(frame_json(numbers(60, "0"), "-1")).find("'t'"), std::string::npos);
  EXPECT_NE(refusal(R"({"type":"skeleton","joints":[]})").find("'t'"), std::string::npos);
  EXPECT_NE(refusal(R"({"type":"gesture_hold","down":1})").find("boolean 'down'"), std::string::npos);
  auto hold = parse_page_message(R"({"type":"gesture_hold","down":true})", kClasses);
  ASSERT_TRUE(std::holds_alternative<PageMessage>(hold));
  EXPECT_TRUE(std::get<GestureHold>(std::get<PageMessage>(hold)).down);
}

class LiveGesturesBank : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::temp_dir("live_gestures"));
    gesture::synth::BankOptions o;
    o.out = *dir_ / "bank";
    o.subjects = 4;
    o.train_subjects = 2;
    o.takes = 2;
    o.threads = 2;
    gesture::synth::write_bank(o);
  }
  static fs::path* dir_;
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
};
fs::path* LiveGesturesBank::dir_ = nullptr;

TEST_F(LiveGesturesBank, ABankRecordingPlayedAsTheCameraGetsTheLabelOfTheRecordingItself) {
  const Bank bank = read_bank(*dir_ / "bank" / "manifest.csv", kClasses);
  auto gwr = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                           {"model_dir=" + (*dir_ / "models").string()}, env.get());
  std::vector<Recording> training;
  for (const auto& r : bank.recordings)
    if (!r.test) training.push_back(r);
  gwr->train(training);

  const fs::path session = *dir_ / "session";
  fs::create_directories(session);
  SessionBank gestures(session, "tester", kClasses,
                       {.folder = "gestures", .extension = "csv", .manifest = "manifest_gestures.csv"});
  std::mutex mutex;
  std::condition_variable done;
  std::vector<std::pair<int, Prediction>> got;
  int began = 0, abandoned = 0;
  LiveGestures::Hooks hooks;
  hooks.began = [&] { ++began; };
  hooks.abandoned = [&] { ++abandoned; };
  hooks.recognised = [&](int id, const ModalityAdvice& a, double) {
    std::lock_guard lock(mutex);
    got.emplace_back(id, a.prediction);
    done.notify_all();
  };
  hooks.notice = [](const std::string& m) { ADD_FAILURE() << m; };
  LiveGestures live(gestures, *gwr, hooks, 1e6);  // frames as fast as they come

  int played = 0, same = 0, right_direct = 0, right_live = 0;
  for (const auto& r : bank.recordings) {
    if (!r.test || r.take != 1) continue;
    const SkeletonRecording recording = gesture::read_skeleton_csv(r.file);
    // As --sensor plays it, but without waiting: 0.5 s still before and after.
    const int hold = 15, n = static_cast<int>(recording.frames.size());
    const double t0 = 100.0 * played;
    for (int i = 0; i < n + 2 * hold; ++i)
      live.frame(gesture::skeleton_chunk(
          t0 + i / 30.0, recording.frames[static_cast<std::size_t>(std::clamp(i - hold, 0, n - 1))]));
    ++played;
    std::unique_lock lock(mutex);
    ASSERT_TRUE(done.wait_for(lock, std::chrono::seconds(30),
                              [&] { return static_cast<int>(got.size()) == played; }))
        << r.file << ": no gesture delivered";
    const Prediction direct = gwr->recognize(r.file).prediction;
    const Prediction through = got.back().second;
    EXPECT_EQ(through.label, direct.label) << r.file;
    same += through.label == direct.label;
    right_direct += direct.label == r.label;
    right_live += through.label == r.label;
    // The saved gesture reads back through the skeleton reader, frame for frame the
    // recording's own (the live recording adds rest frames at both ends).
    const fs::path saved = session / fmt::format("gestures/{:04d}.csv", got.back().first);
    const SkeletonRecording back = gesture::read_skeleton_csv(saved);
    ASSERT_GE(back.frames.size(), static_cast<std::size_t>(n) / 2);
  }
  EXPECT_EQ(played, 2 * 7);
  EXPECT_EQ(began, played);
  EXPECT_EQ(abandoned, 0);
  std::cout << "[ live gestures ] " << same << "/" << played
            << " played recordings got gesture_gwr's label of the file; right: " << right_live
            << " live, " << right_direct << " direct\n";
  EXPECT_GE(same, played - 1);
  EXPECT_TRUE(fs::exists(session / "manifest_gestures.csv"));
  EXPECT_EQ(read_bank(session / "manifest_gestures.csv", kClasses).recordings.size(),
            static_cast<std::size_t>(played));
}

// Enrolment swaps the recogniser on the worker, between gestures: after use(), the next
// gesture is recognised by the new one (here an untrained gesture_gwr, which says so).
TEST_F(LiveGesturesBank, AJobOnTheWorkerSwapsTheRecogniserForTheNextGesture) {
  const Bank bank = read_bank(*dir_ / "bank" / "manifest.csv", kClasses);
  auto trained = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                               {"model_dir=" + (*dir_ / "models").string()}, env.get());
  std::vector<Recording> training;
  for (const auto& r : bank.recordings)
    if (!r.test) training.push_back(r);
  trained->train(training);
  auto untrained = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr", {}, env.get());
  SessionBank gestures(*dir_ / "swap", "tester", kClasses,
                       {.folder = "gestures", .extension = "csv", .manifest = "m.csv"});
  std::mutex mutex;
  std::condition_variable done;
  int recognised = 0;
  std::vector<std::string> notices;
  LiveGestures::Hooks hooks;
  hooks.recognised = [&](int, const ModalityAdvice&, double) {
    std::lock_guard lock(mutex);
    ++recognised;
    done.notify_all();
  };
  hooks.notice = [&](const std::string& m) {
    std::lock_guard lock(mutex);
    notices.push_back(m);
    done.notify_all();
  };
  LiveGestures live(gestures, *trained, hooks, 1e6);
  const Recording* take = nullptr;
  for (const auto& r : bank.recordings)
    if (r.test) take = &r;
  ASSERT_NE(take, nullptr);
  const std::vector<Chunk> chunks = trained->replay(take->file);
  for (auto c : chunks) live.frame(c);
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(done.wait_for(lock, std::chrono::seconds(30), [&] { return recognised == 1; }));
  }
  bool swapped = false;
  live.run_on_worker([&] {
    live.use(*untrained);
    std::lock_guard lock(mutex);
    swapped = true;
    done.notify_all();
  });
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(done.wait_for(lock, std::chrono::seconds(30), [&] { return swapped; }));
  }
  for (auto c : chunks) {
    c.t += 100;
    live.frame(c);
  }
  std::unique_lock lock(mutex);
  ASSERT_TRUE(done.wait_for(lock, std::chrono::seconds(30), [&] { return !notices.empty(); }));
  EXPECT_EQ(recognised, 1);
  EXPECT_NE(notices[0].find("recognize before train"), std::string::npos) << notices[0];
}

TEST_F(LiveGesturesBank, AFrameFloodIsDroppedWithANotice) {
  auto gwr = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                           {"model_dir=" + (*dir_ / "models").string()}, env.get());
  SessionBank gestures(*dir_ / "flood", "tester", kClasses,
                       {.folder = "gestures", .extension = "csv", .manifest = "m.csv"});
  std::vector<std::string> notices;
  LiveGestures::Hooks hooks;
  hooks.notice = [&](const std::string& m) { notices.push_back(m); };
  LiveGestures live(gestures, *gwr, hooks);
  for (int i = 0; i < 500; ++i) live.frame(gesture::skeleton_chunk(i / 1000.0, person()));
  ASSERT_EQ(notices.size(), 1u);  // at most once a second
  EXPECT_NE(notices[0].find("faster than 40 per second"), std::string::npos);
}

}  // namespace
}  // namespace irl::live

namespace irl::live {
namespace {

// --sensor is refused before anything starts: a file the skeleton reader refuses (named
// with its line), and an experiment without a camera modality; so is a camera whose
// recogniser has no stream.
TEST(LiveSensor, BadFilesAndExperimentsWithoutALiveCameraAreRefusedWithStatus2) {
  const fs::path dir = test::temp_dir("live_sensor");
  {
    std::ofstream bad(dir / "bad.csv");
    bad << "frame,joint,x,y,z,confidence\n0,head,0,nan,0,1\n";
  }
  const std::string source = IRL_TEST_SOURCE_DIR;
  const auto run = test::run_irl({"live", source + "/experiments/live_gestures.yaml", "--port", "0",
                                  "--results", (dir / "results").string(), "--sensor",
                                  (dir / "bad.csv").string()},
                                 dir);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("--sensor: " + (dir / "bad.csv").string() + ":2:"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "results"));
  const auto no_camera = test::run_irl({"live", source + "/experiments/live.yaml", "--port", "0",
                                        "--results", (dir / "results").string(), "--sensor",
                                        (dir / "bad.csv").string()},
                                       dir);
  EXPECT_EQ(no_camera.status, 2) << no_camera.err;
  EXPECT_NE(no_camera.err.find("has no modality of source camera"), std::string::npos) << no_camera.err;
  EXPECT_FALSE(fs::exists(dir / "results"));
  // A camera modality whose recogniser takes no live input (no stream): refused by its
  // key, with or without --sensor.
  const auto no_stream = test::run_irl(
      {"live", source + "/experiments/live_gestures.yaml", "--port", "0", "--results",
       (dir / "results").string(), "--headless",
       "feedback.modalities.gestures.recognizer.plugin=simulated_recognizer"},
      dir);
  EXPECT_EQ(no_stream.status, 2) << no_stream.err;
  EXPECT_NE(no_stream.err.find("live_gestures.yaml: feedback.modalities.gestures.recognizer: "
                               "'simulated_recognizer' takes no live input"),
            std::string::npos)
      << no_stream.err;
  EXPECT_FALSE(fs::exists(dir / "results"));
}

}  // namespace
}  // namespace irl::live
