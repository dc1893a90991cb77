// What a skeleton tracker (OpenNI/NiTE on a Kinect-class sensor) does to the true
// motion: Gaussian error on every joint in every frame, of the order of a centimetre
// or two and largest along the depth axis; single joints dropped for a frame; short
// losses of the gesturing hand; "inferred" joints (confidence 0.5) while the hand moves
// fast. A joint not tracked keeps the position last reported for it, as trackers do;
// its confidence is 0.
#pragma once

#include <utility>
#include <vector>

#include "irl/rng.h"
#include "skeleton.h"

namespace irl::gesture::synth {

struct TrackerErrors {
  double noise_rms = 0.015;  ///< 3D RMS error of a typical joint (torso joints less, hands more), m
  double drop_rate = 0.005;  ///< chance that one joint is untracked in one frame
  std::vector<std::pair<int, int>> hand_losses;  ///< [first, last) frames the hand is lost
  bool losses_take_the_elbow = false;            ///< the elbow is lost with the hand
};

/// Draws one take's errors: noise 1 to 2 cm, drop rate 0.2% to 1%, and none, one or two
/// losses of 3 to 8 frames within [gesture_begin, gesture_end).
TrackerErrors draw_tracker_errors(Rng& rng, int gesture_begin, int gesture_end);

/// Per-joint scale of the noise: torso joints are tracked best, hands and feet worst.
double joint_noise_scale(Joint joint);

/// The recording the tracker reports for the true motion `truth`, whose gesturing arm is
/// (`hand`, `elbow`).
SkeletonRecording observe(const SkeletonRecording& truth, const TrackerErrors& errors, Joint hand,
                          Joint elbow, Rng& rng);

}  // namespace irl::gesture::synth
