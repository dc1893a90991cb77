// The recorded feedback channel on hand-made prediction tables: the share of advice
// accepted equals the tables' share of (integrated) predictions above theta_min within
// sampling error, and a draw only ever returns predictions of the advised class's
// recordings.
#include <gtest/gtest.h>

#include <cmath>

#include "irl/environment.h"
#include "feedback/recorded_feedback.h"
#include "test_support.h"

namespace irl {
namespace {

constexpr int kClasses = 7;

/// Class c: 10 recordings with confidences 0.05, 0.15, ..., 0.95; the first `wrong`
/// of them heard as class (c + 1) % 7.
ModalityPredictions table(int wrong, double shift = 0) {
  ModalityPredictions p;
  p.by_class.resize(kClasses);
  for (int c = 0; c < kClasses; ++c)
    for (int i = 0; i < 10; ++i)
      p.by_class[c].push_back(
          {i < wrong ? (c + 1) % kClasses : c, std::min(1.0, 0.05 + 0.1 * i + shift)});
  p.recordings = kClasses * 10;
  return p;
}

std::unique_ptr<Integration> rule(const std::string& name, std::vector<std::string> names) {
  static const auto env = test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  auto r = test::make_plugin<Integration>(Kind::integration, name, {}, env.get());
  r->bind(names);
  return r;
}

struct Rates {
  double accepted = 0, correct = 0;
};

Rates simulate(const FeedbackChannel& channel, double theta_min, int n) {
  Rng rng(2018);
  int accepted = 0, correct = 0;
  for (int i = 0; i < n; ++i) {
    const int advised = static_cast<int>(rng.below(kClasses));
    const Prediction p = channel.deliver(advised, rng);
    if (p.confidence > theta_min) {
      ++accepted;
      correct += p.label == advised;
    }
  }
  return {static_cast<double>(accepted) / n, static_cast<double>(correct) / std::max(accepted, 1)};
}

TEST(RecordedFeedback, AcceptedShareEqualsTheBanksShareAboveThetaMin) {
  const ModalityPredictions speech = table(3);
  const RecordedDelivery channel({&speech}, rule("unimodal", {"speech"}), "");
  const int n = 200000;
  for (double theta : {0.0, 0.25, 0.5, 0.75}) {
    // Confidences 0.05 .. 0.95: the share above theta is (number of i with 0.05 + 0.1 i > theta)
    // / 10.
    double above = 0;
    for (int i = 0; i < 10; ++i) above += 0.05 + 0.1 * i > theta;
    above /= 10;
    const Rates r = simulate(channel, theta, n);
    const double se = std::sqrt(above * (1 - above) / n);
    EXPECT_NEAR(r.accepted, above, 4 * se + 1e-12) << "theta_min " << theta;
    // The wrong recordings are the least confident ones: above theta, correct share is
    // (accepted - wrong accepted) / accepted.
    double wrong_above = 0;
    for (int i = 0; i < 3; ++i) wrong_above += 0.05 + 0.1 * i > theta;
    if (above > 0) {
      EXPECT_NEAR(r.correct, 1 - wrong_above / (10 * above), 0.01) << theta;
    }
  }
}

TEST(RecordedFeedback, MultimodalAcceptedShareEqualsTheIntegratedPairsShare) {
  const ModalityPredictions speech = table(4), gestures = table(2, 0.02);
  auto cruz = rule("cruz2018", {"speech", "gestures"});
  // Every (speech, gesture) pair of a class is equally likely: the expected share is
  // the share of pairs whose integrated confidence exceeds theta_min.
  const double theta = 0.25;
  double expected = 0;
  for (int c = 0; c < kClasses; ++c)
    for (const auto& s : speech.by_class[c])
      for (const auto& g : gestures.by_class[c])
        expected += cruz->integrate(std::vector<Prediction>{s, g}).confidence > theta;
  expected /= kClasses * 100.0;
  const RecordedDelivery channel({&speech, &gestures}, std::move(cruz), "");
  const int n = 200000;
  const Rates r = simulate(channel, theta, n);
  EXPECT_NEAR(r.accepted, expected, 4 * std::sqrt(expected * (1 - expected) / n));
}

TEST(RecordedFeedback, DrawsOnlyTheAdvisedClassesRecordings) {
  ModalityPredictions p;
  p.by_class.resize(kClasses);
  for (int c = 0; c < kClasses; ++c)
    p.by_class[c] = {{c, 0.1 * (c + 1)}, {c, 0.1 * (c + 1) + 0.05}};
  p.recordings = 2 * kClasses;
  const RecordedDelivery channel({&p}, rule("unimodal", {"speech"}), "");
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) {
    const int advised = i % kClasses;
    const Prediction got = channel.deliver(advised, rng);
    EXPECT_EQ(got.label, advised);
    EXPECT_GE(got.confidence, 0.1 * (advised + 1) - 1e-12);
    EXPECT_LE(got.confidence, 0.1 * (advised + 1) + 0.05 + 1e-12);
  }
}

}  // namespace
}  // namespace irl
