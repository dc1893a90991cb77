// A depth camera as the live session's camera (docs/gestures.md, "Depth camera"): an
// OpenNI2 device's depth stream, each frame fed to the session's gestures as a
// chunk_kind::depth chunk (irl/stream.h), which the camera modality's recogniser turns into
// skeletons (gesture_gwr: the depth hand tracker). Built with OpenNI2 when CMake finds
// it (Debian's libopenni2-dev); without it, opening a camera says so.
#pragma once

#include <atomic>
#include <cstdio>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "irl/stream.h"

namespace irl::live {

class LiveGestures;

/// A pinhole camera's intrinsics in pixels.
struct CameraIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

class DepthCamera {
 public:
  /// Opens the OpenNI2 device at `uri` ("any": the first one found) and starts its depth
  /// stream in millimetres, 320x240 at 30 fps where the device offers it, not mirrored (so
  /// that x is to the right as seen from the sensor, as the formats define). Throws
  /// std::runtime_error naming `uri` with OpenNI2's reason (no device, a device without a
  /// depth stream), or saying that this build has no OpenNI2.
  static std::unique_ptr<DepthCamera> open(const std::string& uri);
  virtual ~DepthCamera() = default;

  /// The stream's intrinsics, from the device's fields of view.
  virtual const CameraIntrinsics& intrinsics() const = 0;
  /// The next depth frame (CV_16UC1, millimetres, 0 = no reading); false if none came
  /// within `timeout_ms`. Called from one thread.
  virtual bool read(cv::Mat& frame, int timeout_ms) = 0;
  /// The device and its stream, for messages: "PrimeSense PS1080 (uri) 320x240 at 30 fps".
  virtual std::string description() const = 0;
};

/// A depth image (CV_16UC1, millimetres) as a chunk_kind::depth chunk (irl/stream.h) at
/// source time `t`, into `chunk` (its storage reused frame after frame).
void depth_chunk(double t, const CameraIntrinsics& intrinsics, const cv::Mat& depth, Chunk& chunk);

/// Reads `camera` until `stop`, feeding every frame to `gestures` at the time it
/// arrived. Reports to `log` after its first second and then every `report_every`
/// seconds how many frames came and in how many a person was found.
void stream_depth_camera(DepthCamera& camera, LiveGestures& gestures, const std::atomic<bool>& stop,
                         std::FILE* log, double report_every = 10);

}  // namespace irl::live
