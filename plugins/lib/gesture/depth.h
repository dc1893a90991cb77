// Depth recordings, the gesture recogniser's second input: a folder of 16-bit PNG
// depth images in millimetres (frame_00000.png, frame_00001.png, ...; 0 = no reading),
// 30 frames per second, with an intrinsics.yaml (fx, fy, cx, cy, in pixels) beside them.
#pragma once

#include <filesystem>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace irl::gesture {

/// The pinhole model of the depth sensor.
struct Intrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  /// The sensor-coordinate point (metres; x right as seen from the sensor, y up, z away)
  /// seen at pixel (u, v) at depth z metres. Image rows grow downwards, so y = -(v - cy) z / fy.
  Eigen::Vector3d back_project(double u, double v, double z) const {
    return {(u - cx) * z / fx, -(v - cy) * z / fy, z};
  }
  /// The pixel (u, v) at which the sensor sees point p (p.z() > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    return {cx + fx * p.x() / p.z(), cy - fy * p.y() / p.z()};
  }
};

struct DepthRecording {
  Intrinsics intrinsics;
  std::vector<cv::Mat> frames;  ///< CV_16UC1, millimetres, all of one size
};

/// Reads and checks a depth recording folder: intrinsics.yaml with positive fx, fy and
/// cx, cy inside the image; frames numbered from 0 without gaps; every PNG 16-bit, one
/// channel, the size of the first. Problems are std::invalid_argument naming the file
/// (and the frame). Also refused: no frames or only one, unknown keys in intrinsics.yaml,
/// frame_*.png files not named frame_%05d.png.
DepthRecording read_depth_recording(const std::filesystem::path& folder);

/// Writes `recording` as such a folder (created if missing).
void write_depth_recording(const std::filesystem::path& folder, const DepthRecording& recording);

}  // namespace irl::gesture
