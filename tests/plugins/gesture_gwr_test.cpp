// The gesture recogniser: the mode-and-confidence rule on hand-made prediction
// sequences, the motion features' refusals, and end to end a small generated bank
// recognised far above chance, with the trained networks saved and reused.
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bank.h"
#include "gesture_classifier.h"
#include "irl/environment.h"
#include "irl/recognizer.h"
#include "motion_features.h"
#include "feedback/recording_bank.h"
#include "test_support.h"

namespace irl::gesture {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(GestureVote, ModeOfTheLastFiveAndConfidenceNOverFive) {
  const std::vector<int> all_same{3, 3, 3, 3, 3};
  EXPECT_EQ(vote_on(all_same, 5).label, 3);
  EXPECT_DOUBLE_EQ(vote_on(all_same, 5).confidence, 1.0);
  // Only the last five count: the early 1s are outvoted.
  const std::vector<int> late{1, 1, 1, 1, 2, 2, 2, 1, 4};
  EXPECT_EQ(vote_on(late, 5).label, 2);
  EXPECT_DOUBLE_EQ(vote_on(late, 5).confidence, 0.6);
  // All different: the most recent label, confidence 1/5 (the minimum, 0.2).
  const std::vector<int> spread{0, 1, 2, 3, 4};
  EXPECT_EQ(vote_on(spread, 5).label, 4);
  EXPECT_DOUBLE_EQ(vote_on(spread, 5).confidence, 0.2);
  // A tie goes to the label predicted last.
  const std::vector<int> tie{5, 6, 5, 6, 0};
  EXPECT_EQ(vote_on(tie, 5).label, 6);
  EXPECT_DOUBLE_EQ(vote_on(tie, 5).confidence, 0.4);
  // Predictions without a label do not vote; N is still out of five.
  const std::vector<int> gaps{kNoLabel, 2, kNoLabel, 2, kNoLabel};
  EXPECT_EQ(vote_on(gaps, 5).label, 2);
  EXPECT_DOUBLE_EQ(vote_on(gaps, 5).confidence, 0.4);
  EXPECT_EQ(vote_on(std::vector<int>{kNoLabel, kNoLabel}, 5).label, kNoLabel);
  EXPECT_EQ(vote_on(std::vector<int>{}, 5).confidence, 0.0);
  // Fewer than five predictions: N / 5 all the same.
  EXPECT_DOUBLE_EQ(vote_on(std::vector<int>{1, 1}, 5).confidence, 0.4);
}

SkeletonRecording standing(int frames) {
  SkeletonRecording r;
  r.frames.resize(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) {
    auto& f = r.frames[static_cast<std::size_t>(i)];
    for (auto& j : f.joints) j = {Eigen::Vector3d(0, 1.0, 2.3), 1.0};
    f[Joint::torso].position = {0, 1.1, 2.3};
    f[Joint::left_shoulder].position = {0.19, 1.4, 2.3};
    f[Joint::right_shoulder].position = {-0.19, 1.4, 2.3};
    f[Joint::left_hand].position = {0.25 + 0.01 * i, 0.9, 2.3};
    f[Joint::right_hand].position = {-0.25, 0.9, 2.3};
  }
  return r;
}

TEST(MotionFeatures, GesturingHandRelativeToTheTorsoInShoulderWidths) {
  const auto f = skeleton_features(standing(30), "r.csv");
  ASSERT_EQ(f.frames.cols(), 30);
  // The moving (left) hand is chosen; at frame 15 it is at x = 0.40, torso x = 0:
  // 0.40 / 0.38 shoulder widths; it moves at 0.3 m/s = 0.789 widths/s, weighted 0.2.
  EXPECT_NEAR(f.frames(0, 15), 0.40 / 0.38, 1e-9);
  EXPECT_NEAR(f.frames(1, 15), -0.2 / 0.38, 1e-9);
  EXPECT_NEAR(f.frames(3, 15), 0.2 * 0.3 / 0.38, 1e-9);
  EXPECT_NEAR(f.frames(4, 15), 0.0, 1e-9);
}

TEST(MotionFeatures, RefusesRecordingsWithoutAGesture) {
  auto one = standing(1);
  EXPECT_THAT([&] { skeleton_features(one, "one.csv"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("one.csv: 1 frame(s)")));
  auto untracked = standing(20);
  for (auto& f : untracked.frames)
    f[Joint::left_hand].confidence = f[Joint::right_hand].confidence = 0;
  EXPECT_THAT(
      [&] { skeleton_features(untracked, "nohand.csv"); },
      ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("nohand.csv: no tracked hand")));
  // A hand tracked in a single frame is not a trajectory either.
  untracked.frames[3][Joint::right_hand].confidence = 1;
  EXPECT_THROW(skeleton_features(untracked, "nohand.csv"), std::invalid_argument);
  // Untracked frames hold the last tracked position.
  auto gap = standing(30);
  for (int i = 10; i < 20; ++i)
    gap.frames[static_cast<std::size_t>(i)][Joint::left_hand].confidence = 0;
  const auto f = skeleton_features(gap, "gap.csv");
  EXPECT_NEAR(f.frames(0, 14), f.frames(0, 12), 1e-9);
}

/// The per-window labels a gesture Recognition lists ("predictions: 3 3 1").
std::vector<int> predictions_of(const std::string& detail) {
  std::istringstream in(detail);
  std::string word;
  in >> word;
  EXPECT_EQ(word, "predictions:");
  std::vector<int> labels;
  for (int label; in >> label;) labels.push_back(label);
  return labels;
}

TEST(GestureGwrDescriptor, VotesOverFivePredictionsByDefault) {
  const auto* entry = test::built_plugins().find(Kind::recognizer, "gesture_gwr");
  ASSERT_NE(entry, nullptr);
  const auto& params = entry->descriptor->params;
  const auto vote =
      std::find_if(params.begin(), params.end(), [](const auto& p) { return p.name == "vote"; });
  ASSERT_NE(vote, params.end());
  ASSERT_TRUE(vote->default_value.has_value());
  EXPECT_EQ(std::get<std::int64_t>(*vote->default_value), 5);
}

class GestureRecognizer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::temp_dir("gesture_gwr"));
    synth::BankOptions o;
    o.out = *dir_ / "bank";
    o.subjects = 5;
    o.train_subjects = 2;
    o.takes = 2;
    o.threads = 2;
    synth::write_bank(o);
  }
  static fs::path* dir_;
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
};
fs::path* GestureRecognizer::dir_ = nullptr;

TEST_F(GestureRecognizer, RecognisesUnseenSubjectsFarAboveChance) {
  std::vector<std::string> classes;
  for (int a = 0; a < env->num_actions(); ++a) classes.emplace_back(env->action_name(a));
  const Bank bank = read_bank(*dir_ / "bank" / "manifest.csv", classes);
  auto gwr = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                           {"model_dir=" + (*dir_ / "models").string()}, env.get());
  gwr->train(bank.recordings);
  int right = 0, tests = 0, telling = 0;
  for (const auto& r : bank.recordings) {
    if (!r.test) continue;
    const Recognition got = gwr->recognize(r.file);
    ++tests;
    EXPECT_GE(got.prediction.confidence, 0.2 - 1e-12);
    EXPECT_LE(got.prediction.confidence, 1.0);
    // Created without `vote`: the paper's mode of the last 5 predictions, N / 5.
    const double fifths = 5 * got.prediction.confidence;
    EXPECT_NEAR(fifths, std::round(fifths), 1e-9) << got.detail;
    const std::vector<int> predictions = predictions_of(got.detail);
    const Prediction of_five = vote_on(predictions, 5);
    EXPECT_EQ(got.prediction.label, of_five.label) << got.detail;
    EXPECT_DOUBLE_EQ(got.prediction.confidence, of_five.confidence) << got.detail;
    for (int other : {3, 4, 6, 7})
      if (vote_on(predictions, other).confidence != of_five.confidence) ++telling;
    if (got.prediction.label == r.label) ++right;
  }
  ASSERT_EQ(tests, 3 * 7 * 2);
  // Some recordings' predictions disagree, so that another vote would have shown.
  EXPECT_GT(telling, 0);
  const double accuracy = static_cast<double>(right) / tests;
  std::cout << "[ small bank ] accuracy " << accuracy << " on " << tests
            << " test recordings of 3 unseen subjects (chance 1/7)\n";
  // Measured 41 of 42 (0.976; 96 to 99% over other banks): the floor allows three more
  // errors (0.905), for banks drawn with other maths libraries; chance is 0.143.
  EXPECT_GE(accuracy, 38.0 / 42 - 1e-9);
  // The trained networks were saved; a second recogniser loads them and agrees.
  ASSERT_EQ(std::distance(fs::directory_iterator(*dir_ / "models"), fs::directory_iterator{}), 1);
  auto again = test::make_plugin<Recognizer>(
      Kind::recognizer, "gesture_gwr", {"model_dir=" + (*dir_ / "models").string()}, env.get());
  again->train(bank.recordings);
  for (const auto& r : bank.recordings)
    if (r.test) {
      EXPECT_EQ(again->recognize(r.file).prediction.label, gwr->recognize(r.file).prediction.label);
    }
}

TEST_F(GestureRecognizer, ADamagedNetworkFileIsRetrainedNotUsed) {
  std::vector<std::string> classes;
  for (int a = 0; a < env->num_actions(); ++a) classes.emplace_back(env->action_name(a));
  const Bank bank = read_bank(*dir_ / "bank" / "manifest.csv", classes);
  const fs::path models = *dir_ / "models_damaged";
  auto first = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                             {"model_dir=" + models.string()}, env.get());
  first->train(bank.recordings);
  const fs::path file = fs::directory_iterator(models)->path();
  const std::string original = test::read_file(file);
  std::string damaged = original;
  damaged[damaged.size() / 2] = damaged[damaged.size() / 2] == '1' ? '2' : '1';
  test::write_file(file, damaged);
  auto second = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                              {"model_dir=" + models.string()}, env.get());
  ::testing::internal::CaptureStderr();
  second->train(bank.recordings);
  EXPECT_THAT(::testing::internal::GetCapturedStderr(), HasSubstr("unusable saved networks"));
  // Rewritten by the retraining: the same bytes the first training wrote.
  EXPECT_EQ(test::read_file(file), original);
  for (const auto& r : bank.recordings)
    if (r.test) {
      EXPECT_EQ(second->recognize(r.file).prediction.label,
                first->recognize(r.file).prediction.label);
    }
  // And then reused: a third recogniser loads the rewritten file, which a retraining
  // would have replaced by another (renamed into place: another inode).
  struct stat before {};
  ASSERT_EQ(::stat(file.c_str(), &before), 0);
  auto third = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                             {"model_dir=" + models.string()}, env.get());
  ::testing::internal::CaptureStderr();
  third->train(bank.recordings);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  struct stat after {};
  ASSERT_EQ(::stat(file.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino) << "the saved networks were rewritten, not reused";
}

/// Writes a small bank with motion of none (the bank tool's default motions) at dir/bank.
fs::path none_bank(const fs::path& dir, int subjects, int train_subjects, int takes,
                   int none_takes) {
  synth::BankOptions o;
  o.out = dir / "bank";
  o.subjects = subjects;
  o.train_subjects = train_subjects;
  o.takes = takes;
  o.none_takes = none_takes;
  o.threads = 2;
  synth::write_bank(o);
  return o.out / "manifest.csv";
}

/// Of a bank's test recordings, the share of none that `gwr` rejects at theta_min 0.25
/// (no label, or a confidence not above it) and the share of advice it keeps.
std::pair<double, double> rejected_and_kept(Recognizer& gwr, const Bank& bank) {
  int none = 0, rejected = 0, advice = 0, kept = 0;
  for (const auto& r : bank.recordings) {
    if (!r.test) continue;
    const Prediction p = gwr.recognize(r.file).prediction;
    const bool passes = p.label != kNoLabel && p.confidence > 0.25;
    if (r.label == kNoLabel) {
      ++none;
      rejected += !passes;
    } else {
      ++advice;
      kept += passes;
    }
  }
  return {none ? static_cast<double>(rejected) / none : 0.0,
          advice ? static_cast<double>(kept) / advice : 0.0};
}

// Saying no: trained with motion of none (the bank tool's idle, talk, scratch and cross),
// the recogniser rejects far more of the unseen subjects' motion of none than when
// trained on the commands alone, and keeps most of their commands; it never answers
// with the class of none itself (only advice classes or no label). The novelty rule
// (novelty_activity) rejects much of it without any recording of none.
TEST(GestureRecognizerSaysNo, MotionOfNoneLearnedIsRejectedAndCommandsKept) {
  const fs::path dir = test::temp_dir("gesture_gwr_none");
  none_bank(dir, 5, 2, 2, 2);
  const auto env = test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  std::vector<std::string> classes;
  for (int a = 0; a < env->num_actions(); ++a) classes.emplace_back(env->action_name(a));
  const Bank bank = read_bank(dir / "bank" / "manifest.csv", classes);
  std::vector<Recording> commands;
  for (const auto& r : bank.recordings)
    if (r.label != kNoLabel) commands.push_back(r);
  auto plain = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr", {"model_dir="}, env.get());
  plain->train(commands);
  auto taught = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr", {"model_dir="}, env.get());
  taught->train(bank.recordings);
  const auto [rejected_plain, kept_plain] = rejected_and_kept(*plain, bank);
  const auto [rejected, kept] = rejected_and_kept(*taught, bank);
  std::cout << "[ none ] rejected at theta_min 0.25: " << rejected << " trained with none, "
            << rejected_plain << " without; commands kept " << kept << " and " << kept_plain
            << "\n";
  for (const auto& r : bank.recordings)
    if (r.test) {
      const Prediction p = taught->recognize(r.file).prediction;
      EXPECT_TRUE(p.label == kNoLabel || (p.label >= 0 && p.label < 7)) << p.label;
    }
  // Measured 0.875 against 0 (21 of 24 against none), every command kept: the floors
  // leave room for banks drawn with other maths libraries.
  EXPECT_GE(rejected, 0.6);
  EXPECT_GE(rejected, rejected_plain + 0.5);
  EXPECT_GE(kept, 0.85);
  // Without recordings of none, the novelty rule alone: windows unlike anything
  // learned predict no label.
  auto novel = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                             {"model_dir=", "novelty_activity=0.6"}, env.get());
  novel->train(commands);
  const auto [rejected_novel, kept_novel] = rejected_and_kept(*novel, bank);
  std::cout << "[ none ] the novelty rule at 0.6 without none: rejected " << rejected_novel
            << ", commands kept " << kept_novel << "\n";
  // Measured 0.79 (19 of 24) rejected and 0.93 of the commands kept.
  EXPECT_GE(rejected_novel, rejected_plain + 0.4);
  EXPECT_GE(kept_novel, 0.75);
}

// irl recognizer eval on a bank with motion of none says how many of it theta_min 0.25
// rejects and how many commands it keeps; its predictions name the class none, and the
// confusion matrix a simulated recogniser reads has rows of advice classes only.
TEST(GestureRecognizerSaysNo, RecognizerEvalReportsTheRejectionOfNone) {
  const fs::path dir = test::temp_dir("gesture_gwr_eval_none");
  none_bank(dir, 3, 1, 1, 1);
  test::write_file(dir / "eval.yaml", "recognizer: {plugin: gesture_gwr, model_dir: \"\"}\nbank: " +
                                          (dir / "bank" / "manifest.csv").string() + "\n");
  const auto run = test::run_irl({"recognizer", "eval", (dir / "eval.yaml").string(), "--out",
                                  (dir / "out").string(), "--cache", (dir / "cache").string(),
                                  "--quiet"});
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("saying no at theta_min 0.25: "));
  EXPECT_THAT(run.out, HasSubstr(" of 8 recordings of none rejected"));
  EXPECT_THAT(run.out, HasSubstr(" of 14 advice recordings kept"));
  EXPECT_THAT(test::read_file(dir / "out" / "predictions.csv"), HasSubstr(",none,"));
  EXPECT_THAT(test::read_file(dir / "out" / "confusion.csv"),
              ::testing::Not(HasSubstr("\nnone,")));
}

// A bank with motion of none feeds irl run as any bank does, by speaker and by teacher:
// the recogniser trains on its recordings of none, the trainer advises only with advice
// recordings.
TEST(GestureRecognizerSaysNo, ABankWithMotionOfNoneRunsByEverySplit) {
  const fs::path dir = test::temp_dir("gesture_gwr_run_none");
  none_bank(dir, 3, 1, 2, 2);
  test::write_file(dir / "run.yaml",
                   "name: none_run\nseed: 1\nrun: {agents: 2, episodes: 4, max_steps: 30}\n"
                   "environment: {plugin: cleaning_table}\nlearner: {plugin: sarsa}\n"
                   "trainer: {plugin: oracle}\naffordance: {plugin: none}\n"
                   "feedback:\n  probability: 0.5\n  theta_min: 0.25\n  delivery: recorded\n"
                   "  integration: {plugin: unimodal}\n  modalities:\n    gestures:\n"
                   "      recognizer: {plugin: gesture_gwr, model_dir: \"\"}\n      bank: " +
                       (dir / "bank" / "manifest.csv").string() + "\n");
  for (const std::vector<std::string>& split :
       {std::vector<std::string>{}, {"feedback.split=teacher", "feedback.train_per_class=1"}}) {
    std::vector<std::string> args = {"run", (dir / "run.yaml").string(), "--results",
                                     (dir / "results").string(), "--cache",
                                     (dir / "cache").string(), "--quiet"};
    args.insert(args.end(), split.begin(), split.end());
    const auto run = test::run_irl(args, dir);
    EXPECT_EQ(run.status, 0) << run.err;
  }
}

TEST_F(GestureRecognizer, RefusesAMalformedRecordingNamingIt) {
  auto gwr =
      test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr", {"model_dir="}, env.get());
  std::vector<std::string> classes;
  for (int a = 0; a < env->num_actions(); ++a) classes.emplace_back(env->action_name(a));
  gwr->train(read_bank(*dir_ / "bank" / "manifest.csv", classes).recordings);
  test::write_file(*dir_ / "bad.csv", "frame,joint,x,y,z\n");
  EXPECT_THAT([&] { gwr->recognize(*dir_ / "bad.csv"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("bad.csv:1: header")));
}

}  // namespace
}  // namespace irl::gesture
