// The depth camera's frames into the live gestures (depth_camera.h).
#include "live/depth_camera.h"

#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "depth_skeleton.h"
#include "live/live_gestures.h"

namespace irl::live {

void stream_depth_camera(DepthCamera& camera, LiveGestures& gestures, const std::atomic<bool>& stop,
                         std::FILE* log, double report_every) {
  using Clock = std::chrono::steady_clock;
  using Seconds = std::chrono::duration<double>;
  gesture::DepthSkeletonTracker tracker(camera.intrinsics());
  const auto start = Clock::now();
  double next_report = 1;
  long frames = 0, people = 0, refused = 0;
  cv::Mat depth;
  while (!stop.load()) {
    const bool got = camera.read(depth, 100);
    const double t = Seconds(Clock::now() - start).count();
    if (got) {
      ++frames;
      try {
        const gesture::SkeletonFrame skeleton = tracker.add(depth);
        people += skeleton[gesture::Joint::torso].tracked();
        gestures.frame(t, skeleton);
      } catch (const std::invalid_argument& e) {
        if (refused++ == 0)
          fmt::print(log, "[irl] depth camera: frame {} skipped: {}\n", frames, e.what());
      }
    }
    if (t >= next_report) {
      fmt::print(log, "[irl] depth camera {}: {} frames in {:.0f} s, a person in {}{}\n",
                 camera.description(), frames, t, people,
                 refused ? fmt::format(", {} frames skipped", refused) : std::string());
      std::fflush(log);
      next_report = t + report_every;
    }
  }
}

}  // namespace irl::live
