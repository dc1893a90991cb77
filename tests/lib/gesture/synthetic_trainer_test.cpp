// The synthetic gesture trainer: each gesture moves the hand the way its class says,
// relative to the body; the arm keeps its lengths; tremor and tracker noise stay within
// their stated sizes; takes are deterministic and survive the CSV format.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "skeleton.h"
#include "synthetic_trainer.h"
#include "test_support.h"

namespace irl::gesture::synth {
namespace {

constexpr std::uint64_t kSeed = 2018;

/// Clean takes (no tracker errors) of several subjects, each both right- and left-handed.
std::vector<Take> clean_takes(Gesture gesture) {
  std::vector<Take> takes;
  for (int k = 0; k < 5; ++k)
    for (bool left : {false, true}) {
      Subject s = make_subject(kSeed, k);
      s.left_handed = left;
      for (int take = 0; take < 3; ++take)
        takes.push_back(synthesise_take(kSeed, s, gesture, take, {true, false}));
    }
  return takes;
}

Eigen::Vector3d at(const Take& t, int frame, Joint j) { return t.body.frames[frame][j].position; }

/// The gesturing hand relative to the torso.
Eigen::Vector3d hand_rel(const Take& t, int frame) {
  return at(t, frame, t.hand) - at(t, frame, Joint::torso);
}

std::string name_of(const Take& t) {
  return std::string(kGestureNames[static_cast<int>(t.gesture)]) + " " + t.subject.id +
         (t.subject.left_handed ? " left-handed" : " right-handed") + " take " +
         std::to_string(t.take);
}

/// Direction changes of a signal, each counted once it has moved `hysteresis` back from
/// its last extreme; `rises` are the moves upwards among them (plus a first move up).
struct Turns {
  int reversals = 0, rises = 0;
};
Turns turns(const std::vector<double>& v, double hysteresis) {
  Turns out;
  if (v.empty()) return out;
  int direction = 0;
  double low = v[0], high = v[0];
  for (double x : v) {
    low = direction > 0 ? low : std::min(low, x);
    high = direction < 0 ? high : std::max(high, x);
    if (direction <= 0 && x > low + hysteresis) {
      out.reversals += direction != 0;
      ++out.rises;
      direction = 1;
      high = x;
    } else if (direction >= 0 && x < high - hysteresis) {
      out.reversals += direction != 0;
      direction = -1;
      low = x;
    }
  }
  return out;
}

/// One coordinate of the hand relative to the torso over the gesture frames where
/// `keep` holds.
std::vector<double> series(
    const Take& t, int axis, const std::function<bool(int)>& keep = [](int) { return true; }) {
  std::vector<double> v;
  for (int i = t.gesture_begin; i < t.gesture_end; ++i)
    if (keep(i)) v.push_back(hand_rel(t, i)[axis]);
  return v;
}

double mean_x_displacement(const Take& t) {
  const auto x = series(t, 0);
  double sum = 0;
  for (double v : x) sum += v - hand_rel(t, 0).x();
  return sum / static_cast<double>(x.size());
}

TEST(SyntheticTrainer, GoLeftAndGoRightMoveTheHandTowardsMinusAndPlusX) {
  for (const Take& t : clean_takes(Gesture::go_left))
    EXPECT_LT(mean_x_displacement(t), -0.1) << name_of(t);
  for (const Take& t : clean_takes(Gesture::go_right))
    EXPECT_GT(mean_x_displacement(t), 0.1) << name_of(t);
}

TEST(SyntheticTrainer, GoHomeBeckonsWithStrokesTowardsTheBodyAtChestHeight) {
  for (const Take& t : clean_takes(Gesture::go_home)) {
    const auto chest = [&](int i) {
      return at(t, i, t.hand).y() > at(t, i, Joint::neck).y() - 0.35;
    };
    EXPECT_GE(turns(series(t, 2, chest), 0.05).rises, 2) << name_of(t);
  }
}

TEST(SyntheticTrainer, GraspReachesForwardBelowTheShoulder) {
  for (const Take& t : clean_takes(Gesture::grasp)) {
    int nearest = t.gesture_begin;  // nearest the sensor relative to the torso
    for (int i = t.gesture_begin; i < t.gesture_end; ++i)
      if (hand_rel(t, i).z() < hand_rel(t, nearest).z()) nearest = i;
    EXPECT_LT(hand_rel(t, nearest).z(), hand_rel(t, 0).z() - 0.25) << name_of(t);
    const Joint shoulder =
        t.hand == Joint::right_hand ? Joint::right_shoulder : Joint::left_shoulder;
    EXPECT_LT(at(t, nearest, t.hand).y(), at(t, nearest, shoulder).y() - 0.15) << name_of(t);
    EXPECT_GT(at(t, nearest, t.hand).y(), at(t, nearest, Joint::right_hip).y()) << name_of(t);
  }
}

TEST(SyntheticTrainer, PlacePushesDownInFrontOfTheBody) {
  for (const Take& t : clean_takes(Gesture::place)) {
    const auto y = series(t, 1, [&](int i) { return hand_rel(t, i).z() < -0.2; });
    double highest = -1e9, drop = 0;
    for (double v : y) highest = std::max(highest, v), drop = std::max(drop, highest - v);
    EXPECT_GT(drop, 0.15) << name_of(t);
  }
}

TEST(SyntheticTrainer, WipeStrokesBackAndForthAlongXAtTableHeight) {
  for (const Take& t : clean_takes(Gesture::wipe)) {
    const auto table = [&](int i) {
      return std::abs(at(t, i, t.hand).y() - (t.subject.stance.y() + t.subject.table_y())) < 0.12 &&
             hand_rel(t, i).z() < -0.2;
    };
    const int reversals = turns(series(t, 0, table), 0.05).reversals;
    EXPECT_GE(reversals, 2) << name_of(t);
    EXPECT_LE(reversals, 9) << name_of(t);
  }
}

TEST(SyntheticTrainer, OnlyAbortRaisesTheHandAboveTheHead) {
  for (int g = 0; g < kGestures; ++g)
    for (const Take& t : clean_takes(static_cast<Gesture>(g))) {
      double above = -1e9;
      for (int i = 0; i < static_cast<int>(t.body.frames.size()); ++i)
        above = std::max(above, at(t, i, t.hand).y() - at(t, i, Joint::head).y());
      if (t.gesture == Gesture::abort) {
        EXPECT_GT(above, 0.05) << name_of(t);
        EXPECT_GE(
            turns(series(t, 0, [&](int i) { return hand_rel(t, i).y() > 0.5; }), 0.05).reversals, 2)
            << name_of(t) << " waves";
      } else {
        EXPECT_LT(above, 0.0) << name_of(t);
      }
    }
}

TEST(SyntheticTrainer, TakesLastTwoToFourSecondsAndRestBeforeAndAfter) {
  for (int g = 0; g < kGestures; ++g)
    for (const Take& t : clean_takes(static_cast<Gesture>(g))) {
      const double seconds = static_cast<double>(t.body.frames.size()) / kFramesPerSecond;
      EXPECT_GE(seconds, kMinTakeSeconds - 0.05) << name_of(t);
      EXPECT_LE(seconds, kMaxTakeSeconds + 1e-9) << name_of(t);
      EXPECT_GE(t.gesture_begin, static_cast<int>(0.3 * 0.7 * kFramesPerSecond)) << name_of(t);
      EXPECT_LE(t.gesture_end, static_cast<int>(t.body.frames.size()) - 6) << name_of(t);
      // At rest, the hand hangs below the hip, still but for sway and tremor.
      EXPECT_LT(at(t, 0, t.hand).y(), at(t, 0, Joint::right_hip).y()) << name_of(t);
      EXPECT_LT((hand_rel(t, 0) - hand_rel(t, t.gesture_begin - 1)).norm(), 0.02) << name_of(t);
    }
}

TEST(SyntheticTrainer, ArmsKeepTheirLengths) {
  for (Gesture g : {Gesture::go_left, Gesture::grasp, Gesture::abort, Gesture::wipe})
    for (const Take& t : clean_takes(g))
      for (const SkeletonFrame& f : t.body.frames)
        for (bool right : {true, false}) {
          const auto& s = f[right ? Joint::right_shoulder : Joint::left_shoulder].position;
          const auto& e = f[right ? Joint::right_elbow : Joint::left_elbow].position;
          const auto& h = f[right ? Joint::right_hand : Joint::left_hand].position;
          ASSERT_NEAR((e - s).norm(), t.subject.upper_arm, 1e-9) << name_of(t);
          ASSERT_NEAR((h - e).norm(), t.subject.forearm, 1e-9) << name_of(t);
        }
}

TEST(SyntheticTrainer, TremorIsSixToTwelveHertzOfAFewMillimetres) {
  const Subject s = make_subject(kSeed, 1);
  for (Gesture g : {Gesture::go_home, Gesture::place})
    for (int take = 0; take < 4; ++take) {
      const Take calm = synthesise_take(kSeed, s, g, take, {false, false});
      const Take shaky = synthesise_take(kSeed, s, g, take, {true, false});
      ASSERT_EQ(calm.body.frames.size(), shaky.body.frames.size());
      double sum2 = 0, largest = 0;
      int sign_changes = 0;
      double last = 0;
      for (std::size_t i = 0; i < calm.body.frames.size(); ++i) {
        const Eigen::Vector3d d =
            shaky.body.frames[i][shaky.hand].position - calm.body.frames[i][calm.hand].position;
        sum2 += d.squaredNorm();
        largest = std::max(largest, d.cwiseAbs().maxCoeff());
        const double y = d.y();  // y is the same in the body frame and the sensor's
        if (i > 0 && y * last < 0) ++sign_changes;
        last = y;
      }
      const double seconds = static_cast<double>(calm.body.frames.size()) / kFramesPerSecond;
      EXPECT_LE(largest, 1.3 * kMaxTremor + 1e-9);
      EXPECT_GT(std::sqrt(sum2 / static_cast<double>(calm.body.frames.size())), 0.0005);
      const double hz = sign_changes / (2 * seconds);
      EXPECT_GE(shaky.tremor_hz, 6.0);
      EXPECT_LE(shaky.tremor_hz, 12.0);
      EXPECT_NEAR(hz, shaky.tremor_hz, 1.5) << "measured from the sign changes";
    }
}

TEST(SyntheticTrainer, TrackerNoiseIsOneToTwoCentimetresAndLargestInDepth) {
  for (int k = 0; k < 4; ++k) {
    const Take t = synthesise_take(kSeed, make_subject(kSeed, k), Gesture::wipe, 0);
    double sum2 = 0, x2 = 0, z2 = 0;
    int n = 0;
    for (std::size_t i = 0; i < t.body.frames.size(); ++i)
      for (int j = 0; j < kJoints; ++j) {
        const JointSample& seen = t.tracked.frames[i].joints[j];
        if (!seen.tracked()) continue;
        const Eigen::Vector3d e = (seen.position - t.body.frames[i].joints[j].position) /
                                  joint_noise_scale(static_cast<Joint>(j));
        sum2 += e.squaredNorm(), x2 += e.x() * e.x(), z2 += e.z() * e.z();
        ++n;
      }
    EXPECT_GE(t.errors.noise_rms, 0.010);
    EXPECT_LE(t.errors.noise_rms, 0.020);
    EXPECT_NEAR(std::sqrt(sum2 / n), t.errors.noise_rms, 0.15 * t.errors.noise_rms);
    EXPECT_GT(z2, 1.5 * x2);
  }
}

TEST(SyntheticTrainer, DropsJointsAndLosesTheHandForAFewFrames) {
  int untracked = 0, samples = 0, losses = 0;
  for (int k = 0; k < 4; ++k)
    for (int take = 0; take < 4; ++take) {
      const Take t = synthesise_take(kSeed, make_subject(kSeed, k), Gesture::go_home, take);
      for (const auto& [first, last] : t.errors.hand_losses) {
        ++losses;
        EXPECT_GE(last - first, 3);
        EXPECT_LE(last - first, 8);
        EXPECT_GE(first, t.gesture_begin);
        EXPECT_LE(last, t.gesture_end);
        for (int i = first; i < last; ++i) {
          EXPECT_FALSE(t.tracked.frames[i][t.hand].tracked());
          if (i > 0) {  // the tracker keeps the position it last reported
            EXPECT_EQ(t.tracked.frames[i][t.hand].position,
                      t.tracked.frames[i - 1][t.hand].position);
          }
        }
      }
      for (const SkeletonFrame& f : t.tracked.frames)
        for (int j = 0; j < kJoints; ++j) {
          if (j == static_cast<int>(t.hand) || j == static_cast<int>(t.elbow)) continue;
          ++samples;
          untracked += !f.joints[j].tracked();
          const double c = f.joints[j].confidence;
          EXPECT_TRUE(c == 0 || c == 1) << "only the gesturing hand is ever inferred (0.5)";
        }
    }
  EXPECT_GT(losses, 0);
  const double rate = static_cast<double>(untracked) / samples;
  EXPECT_GT(rate, 0.001);
  EXPECT_LT(rate, 0.015);
}

TEST(SyntheticTrainer, IsDeterministicForASeed) {
  const auto dir = test::temp_dir("synth");
  const Subject s = make_subject(kSeed, 3);
  write_skeleton_csv(dir / "a.csv", synthesise_take(kSeed, s, Gesture::abort, 2).tracked);
  write_skeleton_csv(dir / "b.csv", synthesise_take(kSeed, s, Gesture::abort, 2).tracked);
  write_skeleton_csv(dir / "c.csv", synthesise_take(kSeed + 1, s, Gesture::abort, 2).tracked);
  write_skeleton_csv(dir / "d.csv", synthesise_take(kSeed, s, Gesture::abort, 3).tracked);
  EXPECT_EQ(test::read_file(dir / "a.csv"), test::read_file(dir / "b.csv"));
  EXPECT_NE(test::read_file(dir / "a.csv"), test::read_file(dir / "c.csv"));
  EXPECT_NE(test::read_file(dir / "a.csv"), test::read_file(dir / "d.csv"));
  const Subject other = make_subject(kSeed, 3);
  EXPECT_EQ(other.height, s.height);
  EXPECT_NE(make_subject(kSeed + 1, 3).height, s.height);
}

TEST(SyntheticTrainer, SubjectsVaryWithinTheirStatedRanges) {
  int left = 0;
  for (int k = 0; k < 200; ++k) {
    const Subject s = make_subject(7, k);
    left += s.left_handed;
    EXPECT_GE(s.height, 1.55);
    EXPECT_LE(s.height, 1.95);
    EXPECT_GE(s.stance.z(), 2.0);
    EXPECT_LE(s.stance.z(), 2.6);
    EXPECT_GE(s.speed, 0.8);
    EXPECT_LE(s.speed, 1.25);
    EXPECT_NEAR(s.arm_length() / s.height, 0.372, 0.03);
  }
  EXPECT_GT(left, 20);  // about one in five
  EXPECT_LT(left, 65);
}

TEST(SyntheticTrainer, WrittenTakesReadBackThroughTheSkeletonReader) {
  const auto dir = test::temp_dir("synth");
  const Take t = synthesise_take(kSeed, make_subject(kSeed, 0), Gesture::grasp, 1);
  write_skeleton_csv(dir / "t.csv", t.tracked);
  const SkeletonRecording back = read_skeleton_csv(dir / "t.csv");
  ASSERT_EQ(back.frames.size(), t.tracked.frames.size());
  for (std::size_t i = 0; i < back.frames.size(); ++i)
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_LT((back.frames[i].joints[j].position - t.tracked.frames[i].joints[j].position)
                    .cwiseAbs()
                    .maxCoeff(),
                1e-4);
      EXPECT_NEAR(back.frames[i].joints[j].confidence, t.tracked.frames[i].joints[j].confidence,
                  1e-3);
    }
}

}  // namespace
}  // namespace irl::gesture::synth
