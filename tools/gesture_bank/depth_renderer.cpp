// The depth renderer: capsules ray-cast in closed form, so that a frame costs well under
// a millisecond and a bank of a few hundred recordings renders in seconds.
#include "depth_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace irl::gesture::synth {

namespace {

using Vec3 = Eigen::Vector3f;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNearest = 0.2f;  // metres; nearer primitives are left out

/// A capsule: the points within r of the segment a-b (a sphere when a == b), with what
/// every ray's intersection needs computed once.
struct Capsule {
  Vec3 a, b;
  float r;
  Vec3 ba = b - a;
  float baba = ba.squaredNorm(), aba = a.dot(ba), aa = a.squaredNorm(), bb = b.squaredNorm();
  float rr = r * r;
  Capsule(const Vec3& a_, const Vec3& b_, float r_) : a(a_), b(b_), r(r_) {}
};

/// Depth t (the ray is t * d, d = (x, y, 1)) at which the ray enters the sphere at c with
/// |c|^2 = cc, or infinity.
inline float sphere_hit(const Vec3& d, float dd, const Vec3& c, float cc, float rr) {
  const float b = d.dot(c);
  const float h = b * b - dd * (cc - rr);
  if (h < 0) return kInf;
  const float t = (b - std::sqrt(h)) / dd;
  return t > 0 ? t : kInf;
}

/// Depth at which the ray enters the capsule's cylinder between its end discs, or
/// infinity. The capsule is the union of this cylinder and its two end spheres, so the
/// nearest of the three entries is the capsule's.
inline float cylinder_hit(const Vec3& d, float dd, const Capsule& c) {
  const float bard = c.ba.dot(d), da = d.dot(c.a);
  const float A = c.baba * dd - bard * bard;
  if (A <= 1e-7f * c.baba * dd) return kInf;  // the ray runs along the axis: the caps decide
  const float B = bard * c.aba - c.baba * da;
  const float C = c.baba * (c.aa - c.rr) - c.aba * c.aba;
  const float h = B * B - A * C;
  if (h < 0) return kInf;
  const float t = (-B - std::sqrt(h)) / A;
  const float y = t * bard - c.aba;
  return t > 0 && y > 0 && y < c.baba ? t : kInf;
}

struct PixelBox {
  int u0, u1, v0, v1;  // inclusive
};

/// A conservative bounding box of the projected sphere: the projections of the corners
/// of its bounding cube (the projection of a convex body lies in that of its hull).
PixelBox sphere_box(const Vec3& c, float r, const Intrinsics& k) {
  float umin = kInf, umax = -kInf, vmin = kInf, vmax = -kInf;
  for (float z : {c.z() - r, c.z() + r})
    for (float s : {-r, r}) {
      const float u = static_cast<float>(k.cx + k.fx * (c.x() + s) / z);
      const float v = static_cast<float>(k.cy - k.fy * (c.y() + s) / z);
      umin = std::min(umin, u), umax = std::max(umax, u);
      vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
  return {static_cast<int>(std::floor(umin)), static_cast<int>(std::ceil(umax)),
          static_cast<int>(std::floor(vmin)), static_cast<int>(std::ceil(vmax))};
}

std::vector<Capsule> body_of(const SkeletonFrame& f, const BodyShape& s) {
  auto p = [&](Joint j) -> Vec3 { return f[j].position.cast<float>(); };
  auto cap = [](const Vec3& a, const Vec3& b, double r) { return Capsule(a, b, float(r)); };
  std::vector<Capsule> body;
  body.reserve(20);
  body.push_back(cap(p(Joint::head), p(Joint::head), s.head));
  body.push_back(cap(p(Joint::neck), p(Joint::head), s.neck));
  const Vec3 pelvis = 0.5f * (p(Joint::left_hip) + p(Joint::right_hip));
  body.push_back(cap(p(Joint::neck), pelvis, s.trunk));
  // The trunk's side columns start a trunk radius inside the shoulders, so that the
  // trunk is as wide as the shoulder joints and the upper arms make the deltoids.
  for (auto [shoulder, hip] : {std::pair{Joint::left_shoulder, Joint::left_hip},
                               std::pair{Joint::right_shoulder, Joint::right_hip}}) {
    const Vec3 inward = (p(Joint::neck) - p(shoulder));
    const float n = inward.norm();
    const Vec3 top =
        n > float(s.trunk) ? Vec3(p(shoulder) + inward * float(s.trunk) / n) : p(Joint::neck);
    body.push_back(cap(top, p(hip), s.trunk));
  }
  const Joint limbs[][3] = {{Joint::left_shoulder, Joint::left_elbow, Joint::left_hand},
                            {Joint::right_shoulder, Joint::right_elbow, Joint::right_hand},
                            {Joint::left_hip, Joint::left_knee, Joint::left_foot},
                            {Joint::right_hip, Joint::right_knee, Joint::right_foot}};
  for (int i = 0; i < 4; ++i) {
    const bool arm = i < 2;
    body.push_back(cap(p(limbs[i][0]), p(limbs[i][1]), arm ? s.upper_arm : s.thigh));
    body.push_back(cap(p(limbs[i][1]), p(limbs[i][2]), arm ? s.forearm : s.shin));
    const Vec3 end = p(limbs[i][2]);
    body.push_back(arm ? cap(end, end, s.hand) : cap(end, end - Vec3(0, 0, 0.12f), s.foot));
  }
  return body;
}

/// splitmix64: a well-mixed 64-bit hash, so that every pixel's noise is independent and
/// depends on (seed, frame, pixel) alone.
inline std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// A standard normal sample from the low 48 of 64 random bits: the sum of three 16-bit
/// uniforms (Irwin-Hall, variance 1/4), close enough to Gaussian for sensor noise and
/// much cheaper.
inline float normal_of(std::uint64_t bits) {
  const float sum = static_cast<float>(bits & 0xffff) + static_cast<float>((bits >> 16) & 0xffff) +
                    static_cast<float>((bits >> 32) & 0xffff);
  return (sum / 65536.0f - 1.5f) * 2.0f;
}

/// Millimetres as a reading: rounded, and 0 kept for "no reading".
inline std::uint16_t to_mm(float mm) {
  return static_cast<std::uint16_t>(std::clamp(mm + 0.5f, 1.0f, 65535.0f));
}

/// True depth (metres, infinity for no surface) to sensor readings.
void add_noise(const std::vector<float>& z, int w, int h, const DepthNoise& noise,
               std::uint64_t seed, cv::Mat& out) {
  const float jump = static_cast<float>(noise.edge_jump_mm / 1000);
  std::vector<unsigned char> edge(z.size(), 0);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      // Infinity minus anything finite is beyond every jump, as it should be.
      if (u + 1 < w && std::abs(z[i] - z[i + 1]) > jump) edge[i] = edge[i + 1] = 1;
      if (v + 1 < h && std::abs(z[i] - z[i + w]) > jump) edge[i] = edge[i + w] = 1;
    }
  // A reading is missing where 16 random bits fall below the pixel's chance of a hole.
  const float plain = static_cast<float>(noise.dropouts) * 65536;
  const float at_edge = static_cast<float>(noise.dropouts + noise.edge_holes) * 65536;
  const float s0 = static_cast<float>(noise.sigma_mm),
              s2 = static_cast<float>(noise.sigma_mm_per_m2);
  for (int v = 0; v < h; ++v) {
    auto* row = out.ptr<std::uint16_t>(v);
    for (int u = 0; u < w; ++u) {
      const int i = v * w + u;
      if (!std::isfinite(z[i])) continue;
      const std::uint64_t bits = mix(seed ^ static_cast<std::uint64_t>(i));
      if (static_cast<float>(bits >> 48) < (edge[i] ? at_edge : plain)) continue;
      const float far = z[i] - 0.4f;
      const float mm = z[i] * 1000 + (s0 + s2 * far * far) * normal_of(bits);
      row[u] = to_mm(mm);
    }
  }
}

}  // namespace

cv::Mat render_depth(const SkeletonFrame& frame, const DepthRenderOptions& options,
                     std::uint64_t frame_index) {
  const DepthCamera& cam = options.camera;
  const Intrinsics& k = cam.intrinsics;
  const int w = cam.width, h = cam.height;
  std::vector<float> z(static_cast<std::size_t>(w) * h,
                       options.wall_m > 0 ? static_cast<float>(options.wall_m) : kInf);
  std::vector<float> xs(w), ys(h);
  for (int u = 0; u < w; ++u) xs[u] = static_cast<float>((u - k.cx) / k.fx);
  for (int v = 0; v < h; ++v) ys[v] = static_cast<float>(-(v - k.cy) / k.fy);

  for (const Capsule& c : body_of(frame, options.body)) {
    if (std::min(c.a.z(), c.b.z()) - c.r < kNearest) continue;
    const PixelBox pa = sphere_box(c.a, c.r, k), pb = sphere_box(c.b, c.r, k);
    const int u0 = std::max(0, std::min(pa.u0, pb.u0)),
              u1 = std::min(w - 1, std::max(pa.u1, pb.u1));
    const int v0 = std::max(0, std::min(pa.v0, pb.v0)),
              v1 = std::min(h - 1, std::max(pa.v1, pb.v1));
    // Where the z-buffer is already nearer than any point of the capsule, skip the ray.
    const float nearest = std::min(c.a.z(), c.b.z()) - c.r;
    for (int v = v0; v <= v1; ++v) {
      float* row = z.data() + static_cast<std::size_t>(v) * w;
      for (int u = u0; u <= u1; ++u) {
        if (row[u] <= nearest) continue;
        const Vec3 d(xs[u], ys[v], 1.0f);
        const float dd = d.squaredNorm();
        float t = sphere_hit(d, dd, c.a, c.aa, c.rr);
        if (c.baba > 0)
          t = std::min({t, sphere_hit(d, dd, c.b, c.bb, c.rr), cylinder_hit(d, dd, c)});
        row[u] = std::min(row[u], t);  // t is the depth: the ray's z component is 1
      }
    }
  }

  cv::Mat out(h, w, CV_16UC1, cv::Scalar(0));
  if (options.noise.enabled) {
    add_noise(z, w, h, options.noise, mix(options.seed) ^ mix(frame_index + 0x5851f42d4c957f2dull),
              out);
    return out;
  }
  for (int v = 0; v < h; ++v) {
    auto* row = out.ptr<std::uint16_t>(v);
    for (int u = 0; u < w; ++u) {
      const float m = z[static_cast<std::size_t>(v) * w + u];
      if (std::isfinite(m)) row[u] = to_mm(m * 1000);
    }
  }
  return out;
}

DepthRecording render_depth_recording(const SkeletonRecording& recording,
                                      const DepthRenderOptions& options) {
  DepthRecording depth;
  depth.intrinsics = options.camera.intrinsics;
  depth.frames.reserve(recording.frames.size());
  for (std::size_t i = 0; i < recording.frames.size(); ++i)
    depth.frames.push_back(render_depth(recording.frames[i], options, i));
  return depth;
}

}  // namespace irl::gesture::synth
