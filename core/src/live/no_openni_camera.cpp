// DepthCamera::open in a build without OpenNI2 (depth_camera.h).
#include <stdexcept>

#include <fmt/format.h>

#include "live/depth_camera.h"

namespace irl::live {

std::unique_ptr<DepthCamera> DepthCamera::open(const std::string& uri) {
  throw std::runtime_error(fmt::format(
      "depth camera '{}': this irl was built without OpenNI2 (install libopenni2-dev and "
      "build again)",
      uri));
}

}  // namespace irl::live
