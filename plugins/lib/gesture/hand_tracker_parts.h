// The depth hand tracker's parts (hand_tracker.h), shared by its three files: the body
// model's constants and the per-frame types; the person's segmentation
// (person_segmentation.cpp); the person as a point cloud and the search for each arm's
// free end (arm_search.cpp). track_hand (hand_tracker.cpp) runs them over a recording.
// Internal to the tracker: not part of the gesture library's interface.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "depth.h"
#include "hand_tracker.h"

namespace irl::gesture::tracker {

// The body model of the hand search, in trunk widths s from the torso centre (adults:
// shoulders about 0.7 s above it and 0.45 s to the side, hips 0.55 s below).
constexpr double kShoulders = 0.7, kShoulderX = 0.45;
constexpr double kHips = 0.55, kLegHalfWidth = 0.42;     // below the hips, this narrow: legs
constexpr double kFeet = 1.4;                            // lower points are legs
constexpr double kHeadHalfWidth = 0.3, kHeadTop = 1.35;  // the head, when its top is not seen
constexpr double kDepthMargin = 1.5;  // the trunk's depth semi-axis, in half depths
// And in metres.
constexpr double kCrown = 0.06;         // below the head's top: its crown
constexpr double kAboveHead = 0.03;     // noise on the head's top
constexpr double kHeadSeen = 0.05;      // a head's top this near the recording's is the head
constexpr double kJoin = 0.04;          // neighbouring points this near are one surface
constexpr double kBucket = 0.002;       // of the surface distances' buckets
constexpr double kCoreFraction = 0.75;  // the trunk's core: at least this deep inside

/// What the first pass finds in one frame.
struct Body {
  bool person = false;
  cv::Rect roi;  // the part of the frame the person can reach into
  cv::Mat mask;  // of roi, 8-bit: the person's pixels with a reading
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double scale = 0;
  double head_top = std::numeric_limits<double>::quiet_NaN();  // sensor y, metres
  double head_x = std::numeric_limits<double>::quiet_NaN();    // sensor x, metres
};

struct Candidate {
  bool ok = false;
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();
  double extension = 0;
};

/// The person: the seed grown to every pixel within the depth band around it that
/// connects to it, within the reach of a hand (1 m) around the seed. Then the torso centre
/// and the trunk width.
bool segment(const cv::Mat& frame, const Intrinsics& k, const HandTrackerOptions& o, Body& body);

/// The body model of the extension measure around one frame's torso centre.
struct Trunk {
  Eigen::Vector3d centre;
  double s = 0, a = 0, b = 0;  // trunk width; the elliptic cylinder's semi-axes
  double head_top = 0;         // height of the head's top above the torso centre

  /// Well in front of the trunk, where a hand may cross the body's midline.
  bool in_front(const Eigen::Vector3d& r) const { return r.z() < -2 * b; }
  /// How far out of the trunk a point is, squared, in trunk radii (an elliptic cylinder
  /// as wide as the trunk that ends at the shoulders); -1 for the head and the legs.
  double extension2(const Eigen::Vector3d& r) const {
    const bool front = in_front(r);
    if (r.y() < -kFeet * s) return -1;
    if (r.y() < -kHips * s && std::abs(r.x()) < kLegHalfWidth * s && !front) return -1;
    if (std::abs(r.x()) < kHeadHalfWidth * s && r.y() > kShoulders * s &&
        r.y() < head_top + kAboveHead && !front)
      return -1;
    const double above = std::max(0.0, r.y() - kShoulders * s);
    return (r.x() * r.x() + above * above) / (a * a) + r.z() * r.z() / (b * b);
  }
  /// Where the shoulder on `side` (0: x < 0) is, about.
  Eigen::Vector3d shoulder(int side) const {
    return centre + Eigen::Vector3d((side == 0 ? -kShoulderX : kShoulderX) * s, kShoulders * s, 0);
  }
};

/// One frame's person (its roi pixels with a reading) as points, with what the hand
/// search asks of each: how far out of the trunk, and how far over the body's surface.
struct Cloud {
  int width = 0, height = 0;       // of the roi
  std::vector<int> index;          // roi pixel -> point, -1 for none
  std::vector<int> pixel;          // point -> roi pixel
  std::vector<Eigen::Vector3f> p;  // sensor coordinates, metres
  std::vector<float> e2;           // Trunk::extension2
  std::vector<float> along;        // from the torso centre over the surface, metres

  /// Calls visit(j) for each point j on the 8 pixels around point i.
  template <class Visit>
  void neighbours(int i, Visit&& visit) const {
    const int u = pixel[i] % width, v = pixel[i] / width;
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du)
        if ((du || dv) && u + du >= 0 && u + du < width && v + dv >= 0 && v + dv < height) {
          const int j = index[(v + dv) * width + u + du];
          if (j >= 0) visit(j);
        }
  }
};

/// The person's points. Their distance over the surface is Dijkstra's over neighbouring
/// pixels whose points are less than kJoin apart, so that a path never jumps across a
/// depth edge; a point the surface does not reach (a hand in front of the body whose
/// forearm points at the sensor) gets its straight distance.
Cloud cloud_of(const cv::Mat& frame, const Intrinsics& k, const Body& body, const Trunk& trunk);

/// The palm centre of a hand whose farthest point is `tip` (at roi pixel `at`): the
/// centroid of the body points near it, at full resolution, moved behind the visible
/// surface.
Eigen::Vector3d palm(const cv::Mat& frame, const Intrinsics& k, const Body& body,
                     const Eigen::Vector3d& tip, cv::Point at, const HandTrackerOptions& o);

/// The hand among the points out of the trunk that `accept` takes: the arm's free end,
/// scored by how far out of the trunk it is, how far from the shoulder and how far over
/// the body's surface. Out of the trunk alone would take the elbow of an arm raised
/// beside the head; straight distances alone the elbow of a hand folded back towards the
/// chest.
template <class Accept>
Candidate arm_end(const Cloud& c, const cv::Mat& frame, const Intrinsics& k, const Body& body,
                  const Trunk& trunk, const Eigen::Vector3d& shoulder, const HandTrackerOptions& o,
                  Accept&& accept) {
  const float out2 = static_cast<float>(o.min_extension * o.min_extension);
  const Eigen::Vector3f to = shoulder.cast<float>();
  // Below the hips, how far down a point is says nothing about its being the hand (a hip
  // is far from the shoulder too).
  const float hips = static_cast<float>(trunk.centre.y() - kHips * trunk.s);
  const float a = static_cast<float>(trunk.a);
  float best = -1;
  int tip = -1;
  for (std::size_t i = 0; i < c.p.size(); ++i) {
    if (c.e2[i] < out2 || !accept((c.p[i].cast<double>() - trunk.centre).eval())) continue;
    Eigen::Vector3f q = c.p[i];
    q.y() = std::max(q.y(), hips);
    const float score = std::sqrt(c.e2[i]) + ((q - to).norm() + c.along[i]) / a;
    if (score > best) best = score, tip = static_cast<int>(i);
  }
  Candidate out;
  if (tip < 0) return out;
  out.ok = true;
  out.extension = std::sqrt(c.e2[tip]);
  const cv::Point at(c.pixel[tip] % c.width, c.pixel[tip] / c.width);
  out.hand = palm(frame, k, body, c.p[tip].cast<double>(), at, o);
  return out;
}

}  // namespace irl::gesture::tracker
