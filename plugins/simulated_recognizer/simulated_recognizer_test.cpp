// simulated_recognizer through its built plugin: the rates of right answers, of no
// label and of each kind of mistake match its dials within sampling error; the
// confidences of right and wrong answers have the Beta means and deviations asked
// for; the same recording always gets the same answer; bad dials are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "irl/environment.h"
#include "irl/recognizer.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

struct Tally {
  int n = 0, right = 0, none = 0;
  std::vector<std::vector<int>> heard;  // [true][heard]
  std::vector<double> right_confidence, wrong_confidence;
};

class SimulatedRecognizer : public ::testing::Test {
 protected:
  void SetUp() override {
    env_ = test::make_plugin<Environment>(Kind::environment, "cleaning_table");
    // 2,800 virtual recordings: 400 per class, each a file of its own content.
    const fs::path dir = test::temp_dir("virtual");
    for (int c = 0; c < env_->num_actions(); ++c)
      for (int t = 0; t < kTakes; ++t) {
        Recording r;
        r.file = dir / (std::to_string(c) + "_" + std::to_string(t) + ".txt");
        test::write_file(r.file, "virtual " + std::to_string(c) + " " + std::to_string(t) + "\n");
        r.label = c;
        r.take = t;
        r.test = true;
        recordings_.push_back(r);
      }
  }
  std::unique_ptr<Recognizer> make(const std::vector<std::string>& dials) {
    return test::make_plugin<Recognizer>(Kind::recognizer, "simulated_recognizer", dials, env_.get());
  }
  Tally tally(Recognizer& r) {
    Tally t;
    const auto k = static_cast<std::size_t>(env_->num_actions());
    t.heard.assign(k, std::vector<int>(k + 1, 0));
    for (const auto& rec : recordings_) {
      const Prediction p = r.recognize_recording(rec).prediction;
      ++t.n;
      if (p.label == kNoLabel) {
        ++t.none;
        EXPECT_EQ(p.confidence, 0.0);
      } else if (p.label == rec.label) {
        ++t.right;
        t.right_confidence.push_back(p.confidence);
      } else {
        t.wrong_confidence.push_back(p.confidence);
      }
      EXPECT_GE(p.confidence, 0.0);
      EXPECT_LE(p.confidence, 1.0);
      ++t.heard[static_cast<std::size_t>(rec.label)]
               [p.label == kNoLabel ? k : static_cast<std::size_t>(p.label)];
    }
    return t;
  }
  int action(const std::string& name) const {
    for (int a = 0; a < env_->num_actions(); ++a)
      if (env_->action_name(a) == name) return a;
    throw std::runtime_error("no action " + name);
  }
  static constexpr int kTakes = 400;
  std::unique_ptr<Environment> env_;
  std::vector<Recording> recordings_;
};

/// |observed share - p| within 4 standard errors of n draws.
void expect_share(int count, int n, double p, const std::string& what) {
  const double se = std::sqrt(p * (1 - p) / n) + 1e-9;
  EXPECT_NEAR(static_cast<double>(count) / n, p, 4 * se + 1e-9) << what;
}

void expect_mean_sd(const std::vector<double>& v, double mean, double sd, const std::string& what) {
  ASSERT_GT(v.size(), 30u) << what;
  double m = 0, ss = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) ss += (x - m) * (x - m);
  const double s = std::sqrt(ss / static_cast<double>(v.size() - 1));
  EXPECT_NEAR(m, mean, 4 * sd / std::sqrt(static_cast<double>(v.size())) + 1e-9) << what << " mean";
  EXPECT_NEAR(s, sd, 0.15 * sd + 1e-9) << what << " standard deviation";
}

TEST_F(SimulatedRecognizer, RatesAndConfidencesFollowTheDials) {
  auto r = make({"accuracy=0.6", "no_label=0.15", "confidence_right_mean=0.8",
                 "confidence_right_sd=0.1", "confidence_wrong_mean=0.35",
                 "confidence_wrong_sd=0.2"});
  const Tally t = tally(*r);
  expect_share(t.right, t.n, 0.6, "accuracy");
  expect_share(t.none, t.n, 0.15, "no label");
  expect_mean_sd(t.right_confidence, 0.8, 0.1, "right");
  expect_mean_sd(t.wrong_confidence, 0.35, 0.2, "wrong");
  // Uniform mistakes: each other class gets about a sixth of a class's mistakes.
  const auto left = static_cast<std::size_t>(action("go_left"));
  int mistakes = 0;
  for (std::size_t j = 0; j < 7; ++j) mistakes += j == left ? 0 : t.heard[left][j];
  for (std::size_t j = 0; j < 7; ++j)
    if (j != left) expect_share(t.heard[left][j], mistakes, 1.0 / 6, "uniform mistake");
}

TEST_F(SimulatedRecognizer, EqualConfidencesSayNothingAboutCorrectness) {
  auto r = make({"accuracy=0.5", "confidence_right_mean=0.6", "confidence_right_sd=0.2",
                 "confidence_wrong_mean=0.6", "confidence_wrong_sd=0.2"});
  const Tally t = tally(*r);
  expect_mean_sd(t.right_confidence, 0.6, 0.2, "right");
  expect_mean_sd(t.wrong_confidence, 0.6, 0.2, "wrong");
}

TEST_F(SimulatedRecognizer, OppositeMistakesSwapLeftAndRight) {
  auto r = make({"accuracy=0.7", "mistakes=opposite"});
  const Tally t = tally(*r);
  const auto left = static_cast<std::size_t>(action("go_left"));
  const auto right = static_cast<std::size_t>(action("go_right"));
  EXPECT_EQ(t.heard[left][right], kTakes - t.heard[left][left]) << "every mistake is go_right";
  EXPECT_EQ(t.heard[right][left], kTakes - t.heard[right][right]);
  const auto wipe = static_cast<std::size_t>(action("wipe"));  // no opposite: uniform
  int spread = 0;
  for (std::size_t j = 0; j < 7; ++j) spread += j != wipe && t.heard[wipe][j] > 0;
  EXPECT_EQ(spread, 6);
}

TEST_F(SimulatedRecognizer, AConfusionFileGivesTheMistakesAndImitateAllRates) {
  const fs::path file = test::temp_dir("confusion") / "confusion.csv";
  // go_left's mistakes all go to grasp; wipe is heard right 1 time in 4, else none.
  test::write_file(file,
                   "true,go_left,go_right,go_home,grasp,place,wipe,abort,none\n"
                   "go_left,5,0,0,5,0,0,0,0\n"
                   "wipe,0,0,0,0,0,1,0,3\n");
  const auto left = static_cast<std::size_t>(action("go_left"));
  const auto grasp = static_cast<std::size_t>(action("grasp"));
  const auto wipe = static_cast<std::size_t>(action("wipe"));
  auto c = make({"accuracy=0.8", "mistakes=confusion", "confusion=" + file.string()});
  Tally t = tally(*c);
  EXPECT_EQ(t.heard[left][grasp], kTakes - t.heard[left][left]);
  expect_share(t.heard[left][left], kTakes, 0.8, "accuracy dial with confusion");
  auto i = make({"mistakes=imitate", "confusion=" + file.string()});
  t = tally(*i);
  expect_share(t.heard[left][left], kTakes, 0.5, "imitated go_left");
  expect_share(t.heard[wipe][wipe], kTakes, 0.25, "imitated wipe");
  expect_share(t.heard[wipe][7], kTakes, 0.75, "imitated wipe's no label");
  expect_share(t.heard[action("abort")][action("abort")], kTakes, 0.8, "a class not in the file");
}

TEST_F(SimulatedRecognizer, TheSameRecordingGetsTheSameAnswerAndAnotherSeedOthers) {
  auto a = make({"accuracy=0.5"}), b = make({"accuracy=0.5"}), c = make({"accuracy=0.5", "seed=2"});
  int differ = 0;
  for (const auto& rec : recordings_) {
    const Prediction x = a->recognize_recording(rec).prediction;
    const Prediction y = b->recognize_recording(rec).prediction;
    ASSERT_EQ(x.label, y.label);
    ASSERT_EQ(x.confidence, y.confidence);
    differ += c->recognize_recording(rec).prediction.label != x.label;
  }
  EXPECT_GT(differ, 500);
  EXPECT_THROW(a->recognize(recordings_[0].file), std::invalid_argument) << "no class, no answer";
}

TEST_F(SimulatedRecognizer, BadDialsAreRefusedWithWhatIsWrong) {
  auto message = [&](const std::vector<std::string>& dials) {
    try {
      make(dials);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({"accuracy=0.8", "no_label=0.3"}).find("add up to more than 1"), std::string::npos);
  EXPECT_NE(message({"confidence_right_mean=0.9", "confidence_right_sd=0.4"}).find("sqrt(m (1 - m))"),
            std::string::npos);
  EXPECT_NE(message({"mistakes=confusion"}).find("name one"), std::string::npos);
  EXPECT_NE(message({"confusion=x.csv"}).find("only with mistakes"), std::string::npos);
  const fs::path bad = test::temp_dir("bad") / "confusion.csv";
  test::write_file(bad, "true,go_left,none\ngo_left,1,x\n");
  EXPECT_NE(message({"mistakes=confusion", "confusion=" + bad.string()}).find(":2: 'x' is no count"),
            std::string::npos);
  test::write_file(bad, "true,go_left,fly,none\n");
  EXPECT_NE(message({"mistakes=confusion", "confusion=" + bad.string()}).find("'fly' is no class"),
            std::string::npos);
}

}  // namespace
}  // namespace irl
