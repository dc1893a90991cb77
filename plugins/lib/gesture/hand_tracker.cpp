// The depth hand tracker (hand_tracker.h). Three passes over the frames: the person, the
// torso centre, the trunk width and the head's top in each; then, with the recording's
// median trunk width and head top (a pose's arms or a raised hand would otherwise move
// the body model), each side's arm end; then the gesturing side and its hand.
#include "hand_tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "hand_tracker_parts.h"

namespace irl::gesture {

namespace {

using namespace tracker;

/// How much a side's candidate moves over the recording: the median distance of its
/// position relative to the body from its per-axis median, metres. A median, because a
/// hand crossing over to the idle hand's side now and then moves that side's candidate
/// for a few frames, while the gesturing hand is away from its rest most of the time.
double spread(const std::vector<std::array<Candidate, 2>>& all, const std::vector<Body>& bodies,
              int side) {
  std::vector<Eigen::Vector3d> r;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i][side].ok) r.push_back(all[i][side].hand - bodies[i].centre);
  if (r.size() < 2) return 0;
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  Eigen::Vector3d centre;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (const auto& p : r) values.push_back(p[axis]);
    centre[axis] = median(values);
  }
  std::vector<double> distances;
  for (const auto& p : r) distances.push_back((p - centre).norm());
  return median(distances);
}

/// The head's top, in sensor coordinates: the lowest tenth of the frames' highest points
/// above the torso centre, because a hand raised over the head hides it in some frames,
/// not in most. Where a frame sees it, the torso centre is moved under the head's crown
/// (the silhouette's trunk shifts with the arms, an arm held against it widens it; the
/// head does not), by the recording's median height of the trunk's centre under the top.
double centre_under_head(std::vector<Body>& bodies) {
  std::vector<double> tops;
  for (const Body& b : bodies)
    if (b.person && !std::isnan(b.head_top)) tops.push_back(b.head_top);
  if (tops.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(tops.begin(), tops.begin() + tops.size() / 10, tops.end());
  const double head_top = tops[tops.size() / 10];
  auto seen = [&](const Body& b) {
    return b.person && !std::isnan(b.head_x) && std::abs(b.head_top - head_top) < kHeadSeen &&
           std::abs(b.head_x - b.centre.x()) < kHeadSeen * 2;
  };
  std::vector<double> below;
  for (const Body& b : bodies)
    if (seen(b)) below.push_back(b.head_top - b.centre.y());
  if (below.empty()) return head_top;
  std::nth_element(below.begin(), below.begin() + below.size() / 2, below.end());
  for (Body& b : bodies)
    if (seen(b)) b.centre.x() = b.head_x, b.centre.y() = b.head_top - below[below.size() / 2];
  return head_top;
}

}  // namespace

HandTrack track_hand(const DepthRecording& recording, const std::filesystem::path& folder,
                     const HandTrackerOptions& o) {
  const std::string name = folder.empty() ? std::string("depth recording") : folder.string();
  if (recording.frames.empty()) throw std::invalid_argument(name + ": no frames");
  const Intrinsics& k = recording.intrinsics;
  if (!(k.fx > 0 && k.fy > 0))
    throw std::invalid_argument(name + ": intrinsics without positive focal lengths");
  const std::size_t n = recording.frames.size();
  std::vector<Body> bodies(n);
  std::vector<double> scales;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Mat& frame = recording.frames[i];
    if (frame.type() != CV_16UC1 || frame.size() != recording.frames[0].size())
      throw std::invalid_argument(
          fmt::format("{} (frame {}): not a CV_16UC1 image of the first frame's size", name, i));
    if (segment(frame, k, o, bodies[i])) scales.push_back(bodies[i].scale);
  }
  HandTrack track;
  track.frames.resize(n);
  if (scales.empty())
    throw std::invalid_argument(
        fmt::format("{}: no person found in any of the {} frames", name, n));
  std::nth_element(scales.begin(), scales.begin() + scales.size() / 2, scales.end());
  track.body_scale = scales[scales.size() / 2];

  const double head_top = centre_under_head(bodies);
  // Per frame, each side's arm end beside the body (which arm moves) and the arm's end
  // on that side or anywhere in front of the body (where that arm's hand is), for either
  // side's arm being the gesturing one.
  std::vector<std::array<Candidate, 2>> beside(n), hands(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!bodies[i].person) continue;
    const double s = track.body_scale;
    const double top = std::isnan(head_top) ? kHeadTop * s : head_top - bodies[i].centre.y();
    const Trunk t{bodies[i].centre, s, s / 2, kDepthMargin * o.trunk_half_depth_m, top};
    const Cloud cloud = cloud_of(recording.frames[i], k, bodies[i], t);
    for (int side = 0; side < 2; ++side) {
      auto end = [&](auto&& accept) {
        return arm_end(cloud, recording.frames[i], k, bodies[i], t, t.shoulder(side), o, accept);
      };
      beside[i][side] = end(
          [&](const Eigen::Vector3d& r) { return (r.x() < 0) == (side == 0) && !t.in_front(r); });
      hands[i][side] = end(
          [&](const Eigen::Vector3d& r) { return (r.x() < 0) == (side == 0) || t.in_front(r); });
    }
  }

  // The gesturing side moves more; with both still (a held pose), it is the one further out.
  const double left = spread(beside, bodies, 0), right = spread(beside, bodies, 1);
  int side = right > left ? 1 : 0;
  if (std::abs(right - left) < 0.03) {
    double out[2] = {0, 0};
    for (const auto& c : beside)
      for (int s = 0; s < 2; ++s) out[s] += c[s].ok ? c[s].extension : 0;
    side = out[1] > out[0] ? 1 : 0;
  }
  track.image_side = side == 1 ? 1 : -1;

  bool any = false, have_last = false;
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    HandFrame& f = track.frames[i];
    f.person = bodies[i].person;
    if (!f.person) continue;
    f.body_centre = bodies[i].centre;
    f.body_scale = bodies[i].scale;
    const Candidate& hand = hands[i][side];
    if (!hand.ok || hand.extension < o.min_extension) continue;
    f.found = any = true;
    f.hand =
        have_last ? Eigen::Vector3d(o.smoothing * last + (1 - o.smoothing) * hand.hand) : hand.hand;
    f.relative = f.hand - f.body_centre;
    last = f.hand, have_last = true;
  }
  if (!any)
    throw std::invalid_argument(fmt::format(
        "{}: no hand found in any of the {} frames (a person in {} of them, but never a hand "
        "{} trunk radii or more from the trunk)",
        name, n, scales.size(), o.min_extension));
  return track;
}

}  // namespace irl::gesture
