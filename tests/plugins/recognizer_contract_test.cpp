// The recognizer contract (core/include/irl/recognizer.h), for every recognizer plugin
// the build makes, on a small bank of its modality made by the project's own tools
// (chosen by the file endings its descriptor declares as inputs): trained on the bank's
// train split, it answers every test recording (as the host asks: recognize_recording) with one of the environment's classes
// or none, with a confidence in [0, 1] (0 for none), the same answer twice and the same
// answer from a second instance trained alike; a file that is not of its modality is an
// std::invalid_argument. A recogniser with a live stream (irl/stream.h), given every test
// recording replayed as a live source gives it and held from its first chunk to its
// last (as the page's push-to-talk or hold button does), ends at least one recording,
// which it saves and reads back with an answer as above (and so is the answer it made
// on the way, if it made one); its chunks come in time order, and what a stream refuses
// it says why. A new recogniser of a known modality is checked without a line
// added here; one of a new modality fails until its bank maker is added below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "contract.h"
#include "feedback/recording_bank.h"
#include "irl/recognizer.h"
#include "registry/registry.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

/// A small bank of a modality: the classes it holds (actions of the cleaning table) and
/// the command that makes it at OUT.
struct BankMaker {
  std::vector<std::string> classes;
  std::string command;  ///< OUT is appended
};

/// The maker of a bank of recordings with a file ending, or none.
std::optional<BankMaker> bank_maker(const std::string& ending) {
  const std::string build = fs::path(IRL_EXE).parent_path().parent_path().string();
  if (ending == ".wav")
    return BankMaker{{"go_left", "go_right", "grasp"},
                     test::source_path("tools/make_speech_bank").string() +
                         " --speakers 2 --train-speakers 1 --snr inf --classes go_left,go_right,grasp"
                         " --out "};
  if (ending == ".csv")  // a GWR trains on every class: all seven
    return BankMaker{{"go_left", "go_right", "go_home", "grasp", "place", "wipe", "abort"},
                     "IRL_BUILD_DIR=" + build + " " +
                         test::source_path("tools/make_gesture_bank").string() +
                         " --subjects 2 --train-subjects 1 --takes 1 --threads 2 --out "};
  return std::nullopt;
}

/// The first input ending of a recogniser that has a bank maker ("" if none); one that
/// declares no inputs reads any recording, and is given a speech bank.
std::string bank_ending(const std::string& plugin) {
  const auto& inputs = test::built_plugins().find(Kind::recognizer, plugin)->descriptor->inputs;
  if (inputs.empty()) return ".wav";
  for (const auto& e : inputs)
    if (bank_maker(e)) return e;
  return "";
}

/// The bank's manifest for a file ending, made once per test program.
fs::path bank_for(const std::string& ending) {
  static std::map<std::string, fs::path> made;
  if (auto it = made.find(ending); it != made.end()) return it->second;
  const fs::path out = test::shared_temp_dir("contract-bank") / "bank";
  const std::string command = bank_maker(ending)->command + out.string();
  if (std::system((command + " > /dev/null 2>&1").c_str()) != 0)
    throw std::runtime_error("failed: " + command);
  return made[ending] = out / "manifest.csv";
}

class RecognizerContract : public ::testing::TestWithParam<test::ContractCase> {
 protected:
  void SetUp() override {
    env_ = test::contract_environment(GetParam().environment);
    ending_ = bank_ending(GetParam().plugin);
    ASSERT_FALSE(ending_.empty())
        << GetParam().plugin << " reads no input that tests/plugins/recognizer_contract_test.cpp "
        << "can make a bank of: add its maker to bank_maker()";
    manifest_ = bank_for(ending_);
    std::vector<std::string> names;
    for (int a = 0; a < env_->num_actions(); ++a) names.emplace_back(env_->action_name(a));
    const Bank bank = read_bank(manifest_, names);
    for (const auto& r : bank.recordings) (r.test ? test_ : train_).push_back(r);
    ASSERT_FALSE(test_.empty());
  }
  std::unique_ptr<Recognizer> trained() {
    auto r = test::contract_plugin_as<Recognizer>(Kind::recognizer, GetParam(), *env_, 1);
    r->train(train_);
    return r;
  }
  std::unique_ptr<Environment> env_;
  fs::path manifest_;
  std::string ending_;
  std::vector<Recording> train_, test_;
};

TEST_P(RecognizerContract, AnswersAClassOrNoneTheSameEveryTime) {
  auto first = trained();
  auto second = trained();
  for (const auto& r : test_) {
    SCOPED_TRACE(r.file.string());
    const Recognition a = first->recognize_recording(r);
    ASSERT_TRUE(a.prediction.label == kNoLabel ||
                (a.prediction.label >= 0 && a.prediction.label < env_->num_actions()))
        << "label " << a.prediction.label;
    ASSERT_GE(a.prediction.confidence, 0.0);
    ASSERT_LE(a.prediction.confidence, 1.0);
    if (a.prediction.label == kNoLabel) {
      EXPECT_EQ(a.prediction.confidence, 0.0);
    }
    const Recognition again = first->recognize_recording(r);
    EXPECT_EQ(again.prediction.label, a.prediction.label);
    EXPECT_EQ(again.prediction.confidence, a.prediction.confidence);
    const Recognition other = second->recognize_recording(r);
    EXPECT_EQ(other.prediction.label, a.prediction.label) << "a second instance trained alike";
    EXPECT_EQ(other.prediction.confidence, a.prediction.confidence);
  }
}

TEST_P(RecognizerContract, AFileNotOfItsModalityIsInvalidArgument) {
  auto r = trained();
  const fs::path dir = test::temp_dir("not-a-recording");
  const fs::path file = ending_ == "/" ? dir / "recording" : dir / ("recording" + ending_);
  test::write_file(ending_ == "/" ? file / "x.txt" : file, "this is no recording of anything\n");
  EXPECT_THROW(r->recognize(file), std::invalid_argument);
}

TEST_P(RecognizerContract, AStreamEndsEveryHeldReplayedRecordingAndReadsItBack) {
  auto r = trained();
  if (!r->stream()) {
    EXPECT_TRUE(r->replay(test_.front().file).empty()) << "replay without a stream";
    GTEST_SKIP() << GetParam().plugin << " takes no live input";
  }
  const fs::path dir = test::temp_dir("stream-contract");
  int saved = 0;
  for (const auto& rec : test_) {
    SCOPED_TRACE(rec.file.string());
    const std::vector<Chunk> chunks = r->replay(rec.file);
    ASSERT_FALSE(chunks.empty());
    auto stream = r->stream();  // a fresh one, as a live session starts with
    int began = 0, ended = 0;
    const auto check = [&](const Recognition& a) {
      EXPECT_TRUE(a.prediction.label == kNoLabel ||
                  (a.prediction.label >= 0 && a.prediction.label < env_->num_actions()))
          << a.prediction.label;
      EXPECT_GE(a.prediction.confidence, 0.0);
      EXPECT_LE(a.prediction.confidence, 1.0);
    };
    const auto take = [&](StreamEvent e) {
      began += e.kind == StreamEvent::Kind::began;
      if (e.kind != StreamEvent::Kind::ended) return;
      ASSERT_TRUE(e.save) << "an ended recording without save";
      const fs::path file = dir / fmt::format("{:04d}{}", ++saved, ending_ == "/" ? ".csv" : ending_);
      e.save(file);
      ++ended;
      check(r->recognize(file));
      if (e.recognition) check(*e.recognition);
    };
    take(stream->hold(true));
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      if (i > 0) {
        ASSERT_GT(chunks[i].t, chunks[i - 1].t) << "chunk " << i;
      }
      StreamEvent e = stream->feed(chunks[i]);
      ASSERT_EQ(e.why.find("refused"), std::string::npos) << e.why;
      take(std::move(e));
    }
    take(stream->hold(false));
    EXPECT_GE(ended, 1) << "nothing cut out of the replayed recording";
    EXPECT_LE(ended, began);
    // A chunk not later than the last one (or outside an utterance) is refused with a
    // reason.
    EXPECT_NE(stream->feed(chunks.front()).why, "");
  }
}

/// Every recogniser with every environment whose actions hold its bank's classes (a
/// recogniser with no bank maker keeps every environment, and fails in SetUp).
std::vector<test::ContractCase> cases() {
  std::vector<test::ContractCase> out;
  for (const auto& c : test::contract_cases(Kind::recognizer)) {
    const std::string ending = bank_ending(c.plugin);
    if (ending.empty()) {
      out.push_back(c);
      continue;
    }
    const auto env = test::contract_environment(c.environment);
    std::vector<std::string> actions;
    for (int a = 0; a < env->num_actions(); ++a) actions.emplace_back(env->action_name(a));
    const std::vector<std::string> classes = bank_maker(ending)->classes;
    const bool has_all = std::all_of(classes.begin(), classes.end(), [&](const std::string& name) {
      return std::find(actions.begin(), actions.end(), name) != actions.end();
    });
    if (has_all) out.push_back(c);
  }
  return out;
}

IRL_FOR_EVERY_PLUGIN(RecognizerContract, cases)

}  // namespace
}  // namespace irl
