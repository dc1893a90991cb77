#include "gesture_stream.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace irl::gesture {

namespace {
constexpr std::size_t kDepthHeader = 6;  // width, height, fx, fy, cx, cy
/// Half a second standing still before and after a replayed recording.
constexpr int kStillFrames = static_cast<int>(kFramesPerSecond / 2);
}  // namespace

Chunk skeleton_chunk(double t, const SkeletonFrame& frame) {
  Chunk c{t, chunk_kind::skeleton, {}};
  c.values.reserve(4 * kJoints);
  for (const auto& j : frame.joints) {
    c.values.insert(c.values.end(), {j.position.x(), j.position.y(), j.position.z()});
    c.values.push_back(j.confidence);
  }
  return c;
}

SkeletonFrame skeleton_of(const Chunk& c) {
  if (c.kind != chunk_kind::skeleton || c.values.size() != 4 * kJoints)
    throw std::invalid_argument(fmt::format(
        "a skeleton frame is {} values (x, y, z, confidence of {} joints); got a {} chunk of {}",
        4 * kJoints, kJoints, c.kind, c.values.size()));
  SkeletonFrame f;
  for (std::size_t j = 0; j < f.joints.size(); ++j) {
    const double* v = &c.values[4 * j];
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(v[k]))
        throw std::invalid_argument(fmt::format("joint {} value {} is not finite", j, k));
    f.joints[j] = {{v[0], v[1], v[2]}, v[3]};
  }
  return f;
}

SkeletonFrame GestureStream::track(const Chunk& c) {
  const auto& v = c.values;
  const bool sized = v.size() >= kDepthHeader && v[0] >= 1 && v[1] >= 1 && v[0] <= 4096 &&
                     v[1] <= 4096 && v[0] == std::floor(v[0]) && v[1] == std::floor(v[1]);
  const int w = sized ? static_cast<int>(v[0]) : 0, h = sized ? static_cast<int>(v[1]) : 0;
  if (!sized || v.size() != kDepthHeader + static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
    throw std::invalid_argument(
        "a depth image is width, height, fx, fy, cx, cy, then width x height depths");
  const Intrinsics k{v[2], v[3], v[4], v[5]};
  if (!tracker_) {
    tracker_.emplace(k);  // refuses focal lengths that are not positive
    intrinsics_ = k;
  } else if (k.fx != intrinsics_.fx || k.fy != intrinsics_.fy || k.cx != intrinsics_.cx ||
             k.cy != intrinsics_.cy) {
    throw std::invalid_argument("a depth image of other intrinsics than the stream's first");
  }
  cv::Mat depth(h, w, CV_16UC1);
  const double* p = v.data() + kDepthHeader;
  for (int r = 0; r < h; ++r) {
    auto* row = depth.ptr<std::uint16_t>(r);
    for (int x = 0; x < w; ++x, ++p)
      row[x] = std::isfinite(*p) && *p > 0 ? static_cast<std::uint16_t>(std::min(*p, 65535.0)) : 0;
  }
  return tracker_->add(depth);  // refuses an image of another size than the first
}

StreamEvent GestureStream::feed(const Chunk& c) {
  SkeletonFrame frame;
  try {
    if (c.kind == chunk_kind::depth)
      frame = track(c);
    else if (c.kind == chunk_kind::skeleton)
      frame = skeleton_of(c);
    else
      throw std::invalid_argument(fmt::format(
          "gesture_gwr takes skeleton frames and depth images, not '{}' chunks", c.kind));
  } catch (const std::invalid_argument& e) {
    StreamEvent refused;
    refused.why = fmt::format("refused a {} frame at t = {} s: {}", c.kind, c.t, e.what());
    return refused;
  }
  StreamEvent e = event_of(segmenter_.add(c.t, frame));
  e.present = frame[Joint::torso].tracked();
  return e;
}

StreamEvent GestureStream::hold(bool down) { return event_of(segmenter_.hold(down)); }

StreamEvent GestureStream::event_of(GestureSegmenter::Result r) const {
  StreamEvent e;
  e.why = std::move(r.why);
  switch (r.event) {
    case GestureSegmenter::Event::none:
      break;
    case GestureSegmenter::Event::began:
      e.kind = StreamEvent::Kind::began;
      break;
    case GestureSegmenter::Event::abandoned:
      e.kind = StreamEvent::Kind::abandoned;
      break;
    case GestureSegmenter::Event::ended:
    case GestureSegmenter::Event::truncated:
      e.kind = StreamEvent::Kind::ended;
      e.save = [recording = std::move(r.recording)](const std::filesystem::path& file) {
        write_skeleton_csv(file, recording);
      };
      break;
  }
  return e;
}

std::vector<Chunk> replay_recording(const std::filesystem::path& file) {
  const bool depth = std::filesystem::is_directory(file);
  // In depth the tracker repeats the first and last images itself (its medians settle).
  const SkeletonRecording r =
      depth ? track_skeleton(read_depth_recording(file), file, kStillFrames) : read_skeleton_csv(file);
  const int still = depth ? 0 : kStillFrames;
  const int n = static_cast<int>(r.frames.size());
  std::vector<Chunk> chunks;
  chunks.reserve(static_cast<std::size_t>(n + 2 * still));
  for (int i = 0; i < n + 2 * still; ++i)
    chunks.push_back(skeleton_chunk(static_cast<double>(i) / kFramesPerSecond,
                                    r.frames[static_cast<std::size_t>(std::clamp(i - still, 0, n - 1))]));
  return chunks;
}

}  // namespace irl::gesture
