// Depth frames as skeleton joints, one at a time (depth_skeleton.h).
#include "depth_skeleton.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hand_tracker_parts.h"

namespace irl::gesture {

namespace {

using namespace tracker;

// Frames of the running medians: the trunk width over 10 s (an arm out of the trunk
// narrows the silhouette, and a gesture of a few seconds must not move the body's scale),
// the head's top over 3 s.
constexpr std::size_t kScaleWindow = 300, kHeadWindow = 90;
constexpr double kInferred = 0.5;      // confidence of a joint from the body model
constexpr double kHeadBelowTop = 0.1;  // the head joint lies this far under the head's top, m
// Half the shoulder width in trunk widths. The silhouette's trunk is wider than the
// shoulders (arms hanging at its sides widen it): on the synthetic gesture bank's bodies
// the skeleton's shoulder width is 0.70 of the tracker's trunk width (median over the
// 4,125 frames of `make_gesture_bank --subjects 6 --takes 1 --depth --seed 7`, six bodies
// none of which is in the default bank or the tests' bank; 10% to 90%: 0.62 to 0.77).
// Real bodies and clothes will differ.
constexpr double kShoulderHalfWidth = 0.35;
// A hand this far out of the trunk (trunk radii) is out; nearer, it rests. Hanging arms
// touch the trunk's cylinder, and their ends flicker between hand and elbow from frame
// to frame (an elbow that sticks out is up to 1.5 radii out), which the segmenter would
// take for movement. Chosen on the default bank's training subjects (s00 to s03, 112
// recordings): of the arm ends of resting bodies (outside the gesture and 5 frames
// either side), 0.13% of 4,530 are out at 1.5, 2.6% at 1.4, 11% at 1.2; of the
// gesturing hand's in the gesture's middle, 6.6% of 6,830 rest at 1.5 (a hand near the
// chest), 4.0% at 1.4.
constexpr double kHandOut = 1.5;

void keep(std::deque<double>& window, double value, std::size_t size) {
  window.push_back(value);
  if (window.size() > size) window.pop_front();
}

/// The value at `fraction` of the sorted window (0.5: the median).
double quantile(const std::deque<double>& window, double fraction) {
  std::vector<double> v(window.begin(), window.end());
  const auto at =
      v.begin() + static_cast<std::ptrdiff_t>(fraction * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

}  // namespace

DepthSkeletonTracker::DepthSkeletonTracker(const Intrinsics& intrinsics, HandTrackerOptions options)
    : k_(intrinsics), o_(options) {
  if (!(k_.fx > 0 && k_.fy > 0))
    throw std::invalid_argument("intrinsics without positive focal lengths");
}

SkeletonFrame DepthSkeletonTracker::add(const cv::Mat& depth) {
  if (depth.type() != CV_16UC1 || depth.empty())
    throw std::invalid_argument("a frame that is not a 16-bit one-channel image");
  if (frames_ == 0) size_ = depth.size();
  if (depth.size() != size_) throw std::invalid_argument("a frame of another size than the first");
  ++frames_;
  SkeletonFrame out;  // every joint untracked
  Body body;
  if (!segment(depth, k_, o_, body)) return out;
  ++person_frames_;

  // The body model from the last frames: the trunk width's median, the head's top as
  // the low tenth of the frames' tops (a raised hand hides it in some), and where this
  // frame sees the head, the torso centre under its crown (as track_hand does).
  keep(scales_, body.scale, kScaleWindow);
  const double s = quantile(scales_, 0.5);
  if (!std::isnan(body.head_top)) keep(tops_, body.head_top, kHeadWindow);
  double top = kHeadTop * s;  // above the torso centre
  if (!tops_.empty()) {
    const double head_top = quantile(tops_, 0.1);
    const bool seen = !std::isnan(body.head_x) && std::abs(body.head_top - head_top) < kHeadSeen &&
                      std::abs(body.head_x - body.centre.x()) < kHeadSeen * 2;
    if (seen) {
      keep(below_, head_top - body.centre.y(), kHeadWindow);
      body.centre.x() = body.head_x;
      body.centre.y() = head_top - quantile(below_, 0.5);
    }
    top = head_top - body.centre.y();
  }
  const Trunk t{body.centre, s, s / 2, kDepthMargin * o_.trunk_half_depth_m, top};
  const Cloud cloud = cloud_of(depth, k_, body, t);

  auto set = [&](Joint j, const Eigen::Vector3d& p, double confidence) {
    out[j] = {p, confidence};
  };
  const Eigen::Vector3d up(0, 1, 0);
  set(Joint::torso, t.centre, 1);
  set(Joint::neck, t.centre + kShoulders * s * up, kInferred);
  set(Joint::head, t.centre + (top - kHeadBelowTop) * up, kInferred);
  // Side 0 is at -x: the person's right.
  constexpr Joint kShoulder[2] = {Joint::right_shoulder, Joint::left_shoulder};
  constexpr Joint kHand[2] = {Joint::right_hand, Joint::left_hand};
  constexpr Joint kHip[2] = {Joint::right_hip, Joint::left_hip};
  Candidate hands[2];
  Eigen::Vector3d shoulders[2];
  for (int side = 0; side < 2; ++side) {
    shoulders[side] = t.centre + Eigen::Vector3d((side == 0 ? -1 : 1) * kShoulderHalfWidth * s,
                                                 kShoulders * s, 0);
    set(kShoulder[side], shoulders[side], kInferred);
    set(kHip[side], shoulders[side] - (kShoulders + kHips) * s * up, kInferred);
    hands[side] = arm_end(
        cloud, depth, k_, body, t, t.shoulder(side), o_,
        [&](const Eigen::Vector3d& r) { return (r.x() < 0) == (side == 0) || t.in_front(r); });
    if (!(hands[side].ok && hands[side].extension >= std::max(kHandOut, o_.min_extension)))
      hands[side].ok = false;
  }
  // One hand in front of the body is both sides' arm end: it is the hand of the side whose
  // hand was nearer to it in the last frame; the other hand stays where it was.
  if (hands[0].ok && hands[1].ok && (hands[0].hand - hands[1].hand).norm() < 2 * o_.hand_radius_m &&
      have_last_) {
    const int other =
        (hands[0].hand - last_hand_[0]).norm() <= (hands[1].hand - last_hand_[1]).norm();
    hands[other].ok = false;
    hands[other].hand = last_hand_[other] - last_centre_ + t.centre;
    hands[other].extension = -1;  // held, not seen
  }
  for (int side = 0; side < 2; ++side) {
    if (hands[side].ok)
      set(kHand[side], hands[side].hand, 1);
    else if (hands[side].extension < 0)
      set(kHand[side], hands[side].hand, kInferred);
    else  // hanging at the side, inside the trunk's cylinder
      set(kHand[side], shoulders[side] - (kShoulders + kHips) * s * up, kInferred);
    last_hand_[side] = out[kHand[side]].position;
  }
  last_centre_ = t.centre;
  have_last_ = true;
  return out;
}

SkeletonRecording track_skeleton(const DepthRecording& recording,
                                 const std::filesystem::path& folder, int still_frames,
                                 const HandTrackerOptions& options) {
  const std::string name = folder.empty() ? std::string("depth recording") : folder.string();
  SkeletonRecording out;
  try {
    DepthSkeletonTracker tracker(recording.intrinsics, options);
    const int n = static_cast<int>(recording.frames.size());
    // A camera has seen the person before the gesture: the tracker's medians first settle
    // on the recording's first second (not output).
    if (still_frames > 0)
      for (int i = 0; i < std::min(n, static_cast<int>(kFramesPerSecond)); ++i)
        tracker.add(recording.frames[static_cast<std::size_t>(i)]);
    for (int i = n ? -still_frames : 0; i < n + (n ? still_frames : 0); ++i)
      out.frames.push_back(
          tracker.add(recording.frames[static_cast<std::size_t>(std::clamp(i, 0, n - 1))]));
    if (tracker.person_frames() == 0)
      throw std::invalid_argument(
          fmt::format("no person found in any of the {} frames", recording.frames.size()));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", name, e.what()));
  }
  return out;
}

}  // namespace irl::gesture
