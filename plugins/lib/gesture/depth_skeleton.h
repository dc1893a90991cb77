// A depth camera's frames as the skeleton format's joints, one frame at a time: the live
// session's depth source (a depth camera through OpenNI2, or a depth recording played as
// the camera) feeds the same gesture segmenter and recogniser as the webcam's skeletons
// (docs/gestures.md, "Depth camera").
//
// Per frame, the hand tracker's parts (hand_tracker_parts.h) find the person, the torso
// centre, the trunk width and each side's arm end. Unlike track_hand, which sees the
// whole recording before it decides which arm gestures, a stream has no future: both
// arms are reported, and the body model's medians (the trunk width, the head's top) are
// taken over the frames of the last few seconds. The joints:
//   - torso: the torso centre; neck and shoulders from the body model (0.7 trunk widths
//     above the centre; 0.70 trunk widths apart, the ratio measured on synthetic bodies
//     of another seed than the banks'); head under the head's top; hips from the model. All but the
//     torso are estimates (confidence 0.5), as a skeleton tracker marks inferred joints.
//   - hands: each side's arm end where it is well out of the trunk (1.5 trunk radii), with
//     confidence 1; otherwise (a hanging arm touches the trunk's cylinder, and its end
//     flickers between hand and elbow) the model's resting hand below the shoulder,
//     confidence 0.5. One hand in
//     front of the body is the arm end of both sides: it goes to the side whose hand was
//     nearer in the last frame, and the other hand is held where it was (0.5).
//   - elbows, knees, feet: not tracked (confidence 0).
// The side at -x (as seen from the sensor) is the person's right, as in the format.
// No person in a frame: every joint untracked. Not thread-safe: one caller.
#pragma once

#include <deque>
#include <filesystem>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "depth.h"
#include "hand_tracker.h"
#include "skeleton.h"

namespace irl::gesture {

class DepthSkeletonTracker final {
 public:
  /// `intrinsics` of the camera; its focal lengths must be positive
  /// (std::invalid_argument otherwise).
  explicit DepthSkeletonTracker(const Intrinsics& intrinsics, HandTrackerOptions options = {});

  /// The skeleton of one depth frame (CV_16UC1, millimetres, 0 = no reading; every frame
  /// of the size of the first: std::invalid_argument otherwise).
  SkeletonFrame add(const cv::Mat& depth);

  /// Frames so far, and of those with a person.
  long frames() const { return frames_; }
  long person_frames() const { return person_frames_; }

 private:
  Intrinsics k_;
  HandTrackerOptions o_;
  cv::Size size_;
  std::deque<double> scales_, tops_, below_;    // the last frames' trunk widths, head tops, ...
  Eigen::Vector3d last_hand_[2], last_centre_;  // the last frame with a person
  bool have_last_ = false;
  long frames_ = 0, person_frames_ = 0;
};

/// A depth recording as the tracker streams it, frame by frame (what `irl live --sensor
/// FOLDER` plays), with its first and last frame shown `still_frames` times more before
/// and after it (a person standing still: the tracker's medians settle, the segmenter
/// learns the rest pose). A recording in which no frame has a person is
/// std::invalid_argument naming `folder`.
SkeletonRecording track_skeleton(const DepthRecording& recording,
                                 const std::filesystem::path& folder = {}, int still_frames = 0,
                                 const HandTrackerOptions& options = {});

}  // namespace irl::gesture
