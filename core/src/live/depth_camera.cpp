// The depth camera's frames into the live gestures (depth_camera.h).
#include "live/depth_camera.h"

#include <chrono>

#include <fmt/format.h>

#include "live/live_gestures.h"

namespace irl::live {

void depth_chunk(double t, const CameraIntrinsics& k, const cv::Mat& depth, Chunk& chunk) {
  CV_Assert(depth.type() == CV_16UC1);
  chunk.t = t;
  chunk.kind = chunk_kind::depth;
  // The layout: width, height, the intrinsics, then the depths row by row.
  chunk.values.assign(
      {static_cast<double>(depth.cols), static_cast<double>(depth.rows), k.fx, k.fy, k.cx, k.cy});
  for (int r = 0; r < depth.rows; ++r) {
    const auto* row = depth.ptr<std::uint16_t>(r);
    chunk.values.insert(chunk.values.end(), row, row + depth.cols);
  }
}

void stream_depth_camera(DepthCamera& camera, LiveGestures& gestures, const std::atomic<bool>& stop,
                         std::FILE* log, double report_every) {
  using Clock = std::chrono::steady_clock;
  using Seconds = std::chrono::duration<double>;
  const CameraIntrinsics& k = camera.intrinsics();
  const auto start = Clock::now();
  double next_report = 1;
  long frames = 0, people = 0;
  cv::Mat depth;
  Chunk chunk{0, chunk_kind::depth, {}};
  while (!stop.load()) {
    const bool got = camera.read(depth, 100);
    const double t = Seconds(Clock::now() - start).count();
    if (got && depth.type() == CV_16UC1) {
      ++frames;
      depth_chunk(t, k, depth, chunk);
      people += gestures.frame(chunk);
    }
    if (t >= next_report) {
      fmt::print(log, "[irl] depth camera {}: {} frames in {:.0f} s, a person in {}\n",
                 camera.description(), frames, t, people);
      std::fflush(log);
      next_report = t + report_every;
    }
  }
}

}  // namespace irl::live
