// The depth hand tracker's hand search (hand_tracker_parts.h): one frame's person as
// points with their distance over the body's surface, and the palm centre of a hand
// found at an arm's free end.
#include <algorithm>
#include <cstdint>

#include "hand_tracker_parts.h"

namespace irl::gesture::tracker {

/// The person's points. Their distance over the surface is Dijkstra's over neighbouring
/// pixels whose points are less than kJoin apart, so that a path never jumps across a
/// depth edge; a point the surface does not reach (a hand in front of the body whose
/// forearm points at the sensor) gets its straight distance.
Cloud cloud_of(const cv::Mat& frame, const Intrinsics& k, const Body& body, const Trunk& trunk) {
  Cloud c;
  c.width = body.roi.width, c.height = body.roi.height;
  c.index.assign(static_cast<std::size_t>(c.width) * c.height, -1);
  const cv::Mat depth = frame(body.roi);
  const Eigen::Vector3f centre = trunk.centre.cast<float>();
  int seed = -1;
  float nearest = std::numeric_limits<float>::infinity();
  for (int v = 0; v < depth.rows; ++v) {
    const auto* d = depth.ptr<std::uint16_t>(v);
    const auto* m = body.mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (!m[u]) continue;
      const Eigen::Vector3d p = k.back_project(body.roi.x + u, body.roi.y + v, d[u] / 1000.0);
      const int i = static_cast<int>(c.p.size());
      c.index[v * c.width + u] = i;
      c.pixel.push_back(v * c.width + u);
      c.p.push_back(p.cast<float>());
      c.e2.push_back(static_cast<float>(trunk.extension2(p - trunk.centre)));
      const float flat = (c.p.back() - centre).head<2>().squaredNorm();
      if (flat < nearest) nearest = flat, seed = i;
    }
  }
  c.along.assign(c.p.size(), std::numeric_limits<float>::infinity());
  if (seed < 0) return c;
  // Dial's Dijkstra: buckets of kBucket metres, no wider than the step between
  // neighbouring pixels, so that a point taken from a bucket is final.
  std::vector<std::vector<int>> buckets(1);
  auto push = [&](float g, int i) {
    const auto b = static_cast<std::size_t>(g / static_cast<float>(kBucket));
    if (b >= buckets.size()) buckets.resize(b + 1);
    buckets[b].push_back(i);
  };
  c.along[seed] = 0;
  push(0, seed);
  for (std::size_t b = 0; b < buckets.size(); ++b)
    for (std::size_t n = 0; n < buckets[b].size(); ++n) {
      const int i = buckets[b][n];
      const float g = c.along[i];
      if (static_cast<std::size_t>(g / static_cast<float>(kBucket)) != b) continue;  // moved
      c.neighbours(i, [&](int j) {
        if (c.along[j] <= g) return;
        const float step = (c.p[j] - c.p[i]).norm();
        if (step < static_cast<float>(kJoin) && g + step < c.along[j])
          c.along[j] = g + step, push(g + step, j);
      });
    }
  for (std::size_t i = 0; i < c.p.size(); ++i)
    if (std::isinf(c.along[i])) c.along[i] = (c.p[i] - centre).norm();
  return c;
}

/// The palm centre of a hand whose farthest point is `tip` (at roi pixel `at`): the
/// centroid of the body points near it, at full resolution, moved behind the visible
/// surface.
Eigen::Vector3d palm(const cv::Mat& frame, const Intrinsics& k, const Body& body,
                     const Eigen::Vector3d& tip, cv::Point at, const HandTrackerOptions& o) {
  const cv::Mat depth = frame(body.roi);
  const int reach = static_cast<int>(std::ceil(o.hand_radius_m * k.fx / tip.z())) + 1;
  const double r2 = o.hand_radius_m * o.hand_radius_m;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (int v = std::max(0, at.y - reach); v <= std::min(depth.rows - 1, at.y + reach); ++v) {
    const auto* d = depth.ptr<std::uint16_t>(v);
    const auto* m = body.mask.ptr<std::uint8_t>(v);
    for (int u = std::max(0, at.x - reach); u <= std::min(depth.cols - 1, at.x + reach); ++u) {
      if (!m[u]) continue;
      const Eigen::Vector3d p = k.back_project(body.roi.x + u, body.roi.y + v, d[u] / 1000.0);
      if ((p - tip).squaredNorm() <= r2) sum += p, ++n;
    }
  }
  return sum / n + Eigen::Vector3d(0, 0, o.hand_depth_m);
}

}  // namespace irl::gesture::tracker
