// Hand-independent motion features (after Parisi et al., HandSOM 2014): per frame, the
// gesturing hand (whichever it is) relative to the torso, scaled by the body's width
// (the shoulder width of a skeleton, the trunk width of a depth silhouette), and its
// velocity. Not mirrored: left and right are directions of the task, so a left-handed
// trainer's "go left" must still point to -x.
//
// Joints that were not tracked in a frame hold their last tracked value (the first
// tracked value before that); positions are smoothed by a centred moving average before
// the velocity is taken as a centred difference, as the sensor's 1 to 2 cm noise would
// otherwise swamp the velocity.
#pragma once

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "hand_tracker.h"
#include "skeleton.h"

namespace irl::gesture {

struct FeatureOptions {
  int smoothing_frames = 5;      ///< centred moving average of the positions (odd)
  int velocity_span = 2;         ///< velocity from positions this many frames either side
  double velocity_weight = 0.2;  ///< velocity (body widths per second) is scaled by this
  double rest_distance = 0.3;    ///< the hand this far (body widths) from its rest pose is active
};

inline constexpr int kFeatureSize = 6;  ///< relative position (3), weighted velocity (3)

/// A recording's features, one column per frame, and which frames are part of the
/// gesture proper (the hand away from where it rests at the start and the end).
struct MotionFeatures {
  Eigen::MatrixXd frames;                  ///< kFeatureSize x frames
  std::vector<bool> active;                ///< per frame
  int first_active = 0, last_active = -1;  ///< the active segment, inclusive
};

/// The recording needs at least 2 frames and a hand tracked in at least 2 of them;
/// otherwise std::invalid_argument naming `file`.
MotionFeatures skeleton_features(const SkeletonRecording& recording,
                                 const std::filesystem::path& file,
                                 const FeatureOptions& options = {});

/// The same features from a depth recording's hand track.
MotionFeatures depth_features(const HandTrack& track, const std::filesystem::path& folder,
                              const FeatureOptions& options = {});

}  // namespace irl::gesture
