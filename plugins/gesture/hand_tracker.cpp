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

namespace irl::gesture {

namespace {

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
