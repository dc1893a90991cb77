// The depth recording reader (plugins/lib/gesture/depth.h) on arbitrary intrinsics.yaml
// files beside two fixed valid frames: every problem must be std::invalid_argument, and
// accepted intrinsics are finite, with positive focal lengths and the principal point
// inside the image. (The PNG bytes themselves are libpng's to check.)
#include <cmath>
#include <cstdlib>

#include <opencv2/core.hpp>

#include "depth.h"
#include "depth_png.h"
#include "fuzz_support.h"

namespace {

constexpr int kWidth = 8, kHeight = 6;

const std::filesystem::path& folder() {
  static const std::filesystem::path dir = [] {
    const auto d = irl::fuzz::scratch() / "depth";
    std::filesystem::create_directories(d);
    cv::Mat frame(kHeight, kWidth, CV_16UC1, cv::Scalar(1500));
    for (int i = 0; i < 2; ++i)
      if (!irl::gesture::write_depth_png(d / ("frame_0000" + std::to_string(i) + ".png"), frame))
        std::abort();
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  irl::fuzz::write_file(folder() / "intrinsics.yaml", irl::fuzz::as_text(data, size));
  try {
    const auto recording = irl::gesture::read_depth_recording(folder());
    const auto& k = recording.intrinsics;
    if (recording.frames.size() != 2 || !(k.fx > 0 && k.fy > 0) || !std::isfinite(k.fx) ||
        !std::isfinite(k.fy) || !(k.cx >= 0 && k.cx < kWidth && k.cy >= 0 && k.cy < kHeight))
      std::abort();
  } catch (const std::invalid_argument& e) {
    irl::fuzz::check_message(e.what());
  }
  return 0;
}
