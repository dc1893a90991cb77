// The depth hand tracker's first pass (hand_tracker_parts.h): in one frame, the person
// (the largest edge-free region of human size, grown to a depth band around it), the
// torso centre and trunk width, and the head's top and crown.
#include <algorithm>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "hand_tracker_parts.h"

namespace irl::gesture::tracker {

namespace {

/// The median of a histogram of millimetres in 1 cm bins, metres.
double median_m(const std::vector<int>& histogram, int count) {
  int seen = 0;
  for (std::size_t bin = 0; bin < histogram.size(); ++bin)
    if ((seen += histogram[bin]) * 2 >= count) return (static_cast<double>(bin) + 0.5) / 100;
  return 0;
}

/// Where the person is, found at half resolution (a quarter of the work; the person
/// is large): the largest region without depth edges whose size could be a person's
/// (a wall spans the image, a floor is wider than anyone).
struct Seed {
  cv::Mat labels;  // half resolution
  int label = 0;
  cv::Rect box;  // full resolution
  double z = 0;  // median depth, metres
};

bool find_seed(const cv::Mat& depth, const Intrinsics& k, const HandTrackerOptions& o, Seed& seed) {
  cv::Mat small(depth.rows / 2, depth.cols / 2, CV_16UC1);
  for (int v = 0; v < small.rows; ++v) {
    const auto* d = depth.ptr<std::uint16_t>(2 * v);
    auto* out = small.ptr<std::uint16_t>(v);
    for (int u = 0; u < small.cols; ++u) out[u] = d[2 * u];
  }
  cv::Mat hi, lo;
  cv::dilate(small, hi, cv::Mat());
  cv::erode(small, lo, cv::Mat());
  cv::Mat interior(small.size(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < small.rows; ++v) {
    const auto *h = hi.ptr<std::uint16_t>(v), *l = lo.ptr<std::uint16_t>(v);
    auto* out = interior.ptr<std::uint8_t>(v);
    // A depth edge: neighbours 3 cm plus 3% apart, well above the sensor's noise.
    for (int u = 0; u < small.cols; ++u)
      if (l[u] > 0 && h[u] - l[u] <= 30 + 0.03 * h[u]) out[u] = 255;
  }
  cv::Mat stats, centroids;
  const int n =
      cv::connectedComponentsWithStats(interior, seed.labels, stats, centroids, 8, CV_32S);
  std::vector<double> sum(n, 0);
  for (int v = 0; v < small.rows; ++v) {
    const auto* d = small.ptr<std::uint16_t>(v);
    const auto* l = seed.labels.ptr<int>(v);
    for (int u = 0; u < small.cols; ++u) sum[l[u]] += d[u];
  }
  double best = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (4 * area < o.min_person_pixels) continue;
    const double z = sum[i] / area / 1000;
    const int left = stats.at<int>(i, cv::CC_STAT_LEFT);
    const int width = stats.at<int>(i, cv::CC_STAT_WIDTH);
    const double wide = 2 * width * z / k.fx,
                 tall = 2 * stats.at<int>(i, cv::CC_STAT_HEIGHT) * z / k.fy;
    if (wide > 2.5 || tall > 2.5 || (left == 0 && left + width == small.cols)) continue;
    const double physical = area * z * z;
    if (physical > best) best = physical, seed.label = i;
  }
  if (seed.label == 0) return false;
  std::vector<int> histogram(1000, 0);
  for (int v = 0; v < small.rows; ++v) {
    const auto* d = small.ptr<std::uint16_t>(v);
    const auto* l = seed.labels.ptr<int>(v);
    for (int u = 0; u < small.cols; ++u)
      if (l[u] == seed.label) ++histogram[std::min(999, d[u] / 10)];
  }
  seed.z = median_m(histogram, stats.at<int>(seed.label, cv::CC_STAT_AREA));
  seed.box = {2 * stats.at<int>(seed.label, cv::CC_STAT_LEFT),
              2 * stats.at<int>(seed.label, cv::CC_STAT_TOP),
              2 * stats.at<int>(seed.label, cv::CC_STAT_WIDTH),
              2 * stats.at<int>(seed.label, cv::CC_STAT_HEIGHT)};
  return true;
}

}  // namespace

/// The person: the seed grown to every pixel within the depth band around it that
/// connects to it, within the reach of a hand (1 m) around the seed. Then the torso centre
/// and the trunk width.
bool segment(const cv::Mat& frame, const Intrinsics& k, const HandTrackerOptions& o, Body& body) {
  if (frame.rows < 8 || frame.cols < 8) return false;  // no room for anyone
  Seed seed;
  if (!find_seed(frame, k, o, seed)) return false;
  const int reach = static_cast<int>(std::ceil(1.0 * k.fx / seed.z));
  body.roi = cv::Rect(seed.box.x - reach, seed.box.y - reach, seed.box.width + 2 * reach,
                      seed.box.height + 2 * reach) &
             cv::Rect(0, 0, frame.cols, frame.rows);
  const cv::Mat depth = frame(body.roi);
  const double near = 1000 * std::max(0.0, seed.z - o.band_front_m);
  const double far = 1000 * (seed.z + o.band_back_m);
  cv::Mat band(depth.size(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < depth.rows; ++v) {
    const auto* d = depth.ptr<std::uint16_t>(v);
    auto* out = band.ptr<std::uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u)
      if (d[u] > 0 && d[u] >= near && d[u] <= far) out[u] = 255;
  }
  // Closing bridges the holes a sensor leaves along depth edges, which would otherwise
  // cut a hand in front of the body off it.
  cv::Mat closed, grown;
  cv::morphologyEx(band, closed, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  const int m = cv::connectedComponents(closed, grown, 8, CV_32S);
  std::vector<int> overlap(m, 0);
  for (int v = 0; v < seed.labels.rows; ++v) {
    const auto* l = seed.labels.ptr<int>(v);
    for (int u = 0; u < seed.labels.cols; ++u)
      if (l[u] == seed.label) ++overlap[grown.at<int>(2 * v - body.roi.y, 2 * u - body.roi.x)];
  }
  overlap[0] = 0;
  const int person =
      static_cast<int>(std::max_element(overlap.begin(), overlap.end()) - overlap.begin());
  if (overlap[person] == 0) return false;
  const cv::Mat silhouette = grown == person;
  body.mask = silhouette & band;

  // The trunk is the silhouette's thickest part; its core's centroid is the torso's.
  cv::Mat distance;
  cv::distanceTransform(silhouette, distance, cv::DIST_L2, cv::DIST_MASK_5);
  double deepest = 0;
  cv::Point at;
  cv::minMaxLoc(distance, nullptr, &deepest, nullptr, &at);
  cv::Mat core_labels;
  cv::connectedComponents(distance >= kCoreFraction * deepest, core_labels, 8, CV_32S);
  const int core = core_labels.at<int>(at);
  std::vector<int> histogram(1000, 0);
  double su = 0, sv = 0;
  int count = 0, with_depth = 0;
  for (int v = 0; v < depth.rows; ++v) {
    const auto* d = depth.ptr<std::uint16_t>(v);
    const auto* c = core_labels.ptr<int>(v);
    const auto* p = body.mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (c[u] != core) continue;
      su += u, sv += v, ++count;
      if (p[u]) ++histogram[std::min(999, d[u] / 10)], ++with_depth;
    }
  }
  if (with_depth == 0) return false;
  const double z = median_m(histogram, with_depth);
  body.centre = k.back_project(body.roi.x + su / count, body.roi.y + sv / count, z) +
                Eigen::Vector3d(0, 0, o.trunk_half_depth_m);
  body.scale = 2 * deepest * z / k.fx;
  body.person = true;
  // The highest body point straight above the torso centre: the head's top, unless a
  // hand is raised over it; and the middle of the head's crown below it, which is where
  // the body's axis is, whatever the arms do to the trunk's silhouette.
  const double half = kHeadHalfWidth / 2 * body.scale;
  int top_row = -1;
  for (int v = 0; v < depth.rows && top_row < 0; ++v) {
    const auto* d = depth.ptr<std::uint16_t>(v);
    const auto* p = body.mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (!p[u]) continue;
      const Eigen::Vector3d q = k.back_project(body.roi.x + u, body.roi.y + v, d[u] / 1000.0);
      if (std::abs(q.x() - body.centre.x()) < half) {
        body.head_top = q.y();
        top_row = v;
        break;
      }
    }
  }
  if (top_row >= 0) {
    double sx = 0;
    int crown = 0;
    for (int v = top_row; v < depth.rows; ++v) {
      if (body.head_top - k.back_project(0, body.roi.y + v, body.centre.z()).y() > kCrown) break;
      const auto* d = depth.ptr<std::uint16_t>(v);
      const auto* p = body.mask.ptr<std::uint8_t>(v);
      for (int u = 0; u < depth.cols; ++u) {
        if (!p[u]) continue;
        const Eigen::Vector3d q = k.back_project(body.roi.x + u, body.roi.y + v, d[u] / 1000.0);
        if (std::abs(q.x() - body.centre.x()) < 2 * half) sx += q.x(), ++crown;
      }
    }
    if (crown > 0) body.head_x = sx / crown;
  }
  return true;
}

}  // namespace irl::gesture::tracker
