// The depth hand tracker (hand_tracker.h). Two passes: the first finds the person, the
// torso centre and the trunk width in every frame; the second, with the recording's
// median trunk width (one pose's arms against the trunk would otherwise change how far
// out a hand has to be), finds each side's hand candidate, and then the gesturing side.
#include "hand_tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace irl::gesture {

namespace {

// The body model of the extension measure, in trunk widths s from the torso centre
// (measured on adults: shoulders about 0.7 s above it, the head's top about 1.4 s).
constexpr double kHeadBottom = 0.6, kHeadTop = 1.5, kHeadHalfWidth = 0.35;
constexpr double kLegs = 1.4;           // points lower than this are legs, not a hand
constexpr double kDepthMargin = 1.5;    // the trunk's depth semi-axis, in half depths
constexpr double kCoreFraction = 0.75;  // the trunk's core: at least this deep inside
constexpr double kOut = 2;              // a hand this far out is away from the body

/// What the first pass finds in one frame.
struct Body {
  bool person = false;
  cv::Rect roi;  // the part of the frame the person can reach into
  cv::Mat mask;  // of roi, 8-bit: the person's pixels with a reading
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double scale = 0;
};

struct Candidate {
  bool ok = false;
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();
  double extension = 0;
};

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

/// The person: the seed grown to every pixel within the depth band around it that
/// connects to it, within the reach of a hand (1 m) around the seed. Then the torso centre
/// and the trunk width.
bool segment(const cv::Mat& frame, const Intrinsics& k, const HandTrackerOptions& o, Body& body) {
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
  return true;
}

/// Each side's farthest body point from the trunk (index 0: x < 0, 1: x >= 0), and the
/// palm centre around it.
std::array<Candidate, 2> candidates(const cv::Mat& frame, const Intrinsics& k, const Body& body,
                                    double s, const HandTrackerOptions& o) {
  const cv::Mat depth = frame(body.roi);
  const int x0 = body.roi.x, y0 = body.roi.y;
  const double a = s / 2, b = kDepthMargin * o.trunk_half_depth_m;
  const Eigen::Vector3d& c = body.centre;
  std::array<double, 2> best{0, 0};
  std::array<Eigen::Vector3d, 2> tip;
  std::array<cv::Point, 2> tip_pixel;
  for (int v = 0; v < depth.rows; ++v) {
    const auto* d = depth.ptr<std::uint16_t>(v);
    const auto* p = body.mask.ptr<std::uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (!p[u]) continue;
      const Eigen::Vector3d point = k.back_project(x0 + u, y0 + v, d[u] / 1000.0);
      const Eigen::Vector3d r = point - c;
      if (r.y() < -kLegs * s) continue;
      const bool head_height = r.y() > kHeadBottom * s && r.y() < kHeadTop * s;
      if (head_height && std::abs(r.x()) < kHeadHalfWidth * s && r.z() > -2.5 * b) continue;
      const double above = std::max(0.0, r.y() - kHeadTop * s);
      const double e2 = (r.x() * r.x() + above * above) / (a * a) + r.z() * r.z() / (b * b);
      const int side = r.x() < 0 ? 0 : 1;
      if (e2 > best[side]) best[side] = e2, tip[side] = point, tip_pixel[side] = {u, v};
    }
  }
  std::array<Candidate, 2> out;
  for (int side = 0; side < 2; ++side) {
    if (best[side] == 0) continue;
    const int reach = static_cast<int>(std::ceil(o.hand_radius_m * k.fx / tip[side].z())) + 1;
    const double r2 = o.hand_radius_m * o.hand_radius_m;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int v = std::max(0, tip_pixel[side].y - reach);
         v <= std::min(depth.rows - 1, tip_pixel[side].y + reach); ++v) {
      const auto* d = depth.ptr<std::uint16_t>(v);
      const auto* p = body.mask.ptr<std::uint8_t>(v);
      for (int u = std::max(0, tip_pixel[side].x - reach);
           u <= std::min(depth.cols - 1, tip_pixel[side].x + reach); ++u) {
        if (!p[u]) continue;
        const Eigen::Vector3d point = k.back_project(x0 + u, y0 + v, d[u] / 1000.0);
        if ((point - tip[side]).squaredNorm() <= r2) sum += point, ++n;
      }
    }
    out[side].ok = true;
    out[side].extension = std::sqrt(best[side]);
    out[side].hand = sum / n + Eigen::Vector3d(0, 0, o.hand_depth_m);
  }
  return out;
}

/// How much a side's candidate moves over the recording: the root of the summed
/// variances of its position relative to the body, metres. Only frames where it is well
/// out of the trunk count: at rest, a side's farthest point flickers between the hand
/// and the elbow, which is no motion.
double spread(const std::vector<std::array<Candidate, 2>>& all, const std::vector<Body>& bodies,
              int side) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d square = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Candidate& c = all[i][side];
    if (!c.ok || c.extension < kOut) continue;
    const Eigen::Vector3d r = c.hand - bodies[i].centre;
    mean += r, square += r.cwiseProduct(r), ++n;
  }
  if (n < 2) return 0;
  mean /= n;
  return std::sqrt(std::max(0.0, (square / n - mean.cwiseProduct(mean)).sum()));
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

  std::vector<std::array<Candidate, 2>> all(n);
  for (std::size_t i = 0; i < n; ++i)
    if (bodies[i].person)
      all[i] = candidates(recording.frames[i], k, bodies[i], track.body_scale, o);

  // The gesturing side moves more; with both still (a held pose), it is the one further out.
  const double left = spread(all, bodies, 0), right = spread(all, bodies, 1);
  int side = right > left ? 1 : 0;
  if (std::abs(right - left) < 0.03) {
    double out[2] = {0, 0};
    for (const auto& c : all)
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
    auto usable = [&](const Candidate& c) { return c.ok && c.extension >= o.min_extension; };
    auto near_last = [&](const Candidate& c) {
      return !have_last || (c.hand - last).norm() <= o.max_jump_m;
    };
    const Candidate& mine = all[i][side];
    const Candidate& other = all[i][1 - side];
    // A hand crossing the body's midline shows up as the other side's candidate: near
    // where the hand was last, while this side's is gone or far from it.
    const Candidate* chosen = usable(mine) ? &mine : nullptr;
    if (have_last && usable(other) && near_last(other) &&
        (chosen == nullptr || !near_last(*chosen)))
      chosen = &other;
    if (chosen == nullptr) continue;
    f.found = any = true;
    f.hand = have_last ? Eigen::Vector3d(o.smoothing * last + (1 - o.smoothing) * chosen->hand)
                       : chosen->hand;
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
