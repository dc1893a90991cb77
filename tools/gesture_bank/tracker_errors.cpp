#include "tracker_errors.h"

#include <cmath>

#include "random.h"

namespace irl::gesture::synth {

namespace {

/// Depth is the noisier axis: its standard deviation is this multiple of x's and y's.
constexpr double kDepthNoiseRatio = 1.5;
/// Faster than this (m/s), the tracker infers the hand rather than sees it.
constexpr double kInferredSpeed = 2.0;

}  // namespace

TrackerErrors draw_tracker_errors(Rng& rng, int gesture_begin, int gesture_end) {
  TrackerErrors e;
  e.noise_rms = uniform(rng, 0.010, 0.020);
  e.drop_rate = uniform(rng, 0.002, 0.010);
  const double r = rng.uniform();
  const int losses = r < 0.5 ? 0 : r < 0.85 ? 1 : 2;
  e.losses_take_the_elbow = rng.bernoulli(0.5);
  for (int i = 0; i < losses; ++i) {
    const int length = uniform_int(rng, 3, 8);
    if (gesture_end - gesture_begin <= length) break;
    const int first = uniform_int(rng, gesture_begin, gesture_end - length);
    e.hand_losses.emplace_back(first, first + length);
  }
  return e;
}

double joint_noise_scale(Joint joint) {
  switch (joint) {
    case Joint::left_hand:
    case Joint::right_hand:
    case Joint::left_foot:
    case Joint::right_foot:
      return 1.25;
    case Joint::left_elbow:
    case Joint::right_elbow:
    case Joint::left_knee:
    case Joint::right_knee:
      return 1.0;
    default:
      return 0.8;
  }
}

SkeletonRecording observe(const SkeletonRecording& truth, const TrackerErrors& errors, Joint hand,
                          Joint elbow, Rng& rng) {
  const double sigma = errors.noise_rms / std::sqrt(2 + kDepthNoiseRatio * kDepthNoiseRatio);
  SkeletonRecording seen;
  seen.frames.resize(truth.frames.size());
  auto lost = [&](int frame, Joint joint) {
    if (joint != hand && !(joint == elbow && errors.losses_take_the_elbow)) return false;
    for (const auto& [first, last] : errors.hand_losses)
      if (frame >= first && frame < last) return true;
    return false;
  };
  for (std::size_t i = 0; i < truth.frames.size(); ++i) {
    const int frame = static_cast<int>(i);
    for (int j = 0; j < kJoints; ++j) {
      const auto joint = static_cast<Joint>(j);
      const Eigen::Vector3d& p = truth.frames[i].joints[j].position;
      const double s = sigma * joint_noise_scale(joint);
      // Every draw is made whatever happens to the joint, so that the noise of one
      // joint does not depend on the drops of another.
      const Eigen::Vector3d error(s * normal(rng), s * normal(rng),
                                  kDepthNoiseRatio * s * normal(rng));
      const bool dropped = rng.bernoulli(errors.drop_rate);
      JointSample& out = seen.frames[i].joints[j];
      if (dropped || lost(frame, joint)) {
        out = {i > 0 ? seen.frames[i - 1].joints[j].position : Eigen::Vector3d(p + error), 0.0};
        continue;
      }
      out = {p + error, 1.0};
      if (joint == hand && i > 0 &&
          (p - truth.frames[i - 1].joints[j].position).norm() * kFramesPerSecond > kInferredSpeed)
        out.confidence = 0.5;
    }
  }
  return seen;
}

}  // namespace irl::gesture::synth
