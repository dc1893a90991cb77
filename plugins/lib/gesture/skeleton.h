// Skeleton recordings (issue 5's format; other tools write it): one CSV per
// recording, header `frame,joint,x,y,z,confidence`, one row per joint per frame, 30
// frames per second, frames numbered from 0, the 15 joints of the OpenNI/NiTE
// skeleton, metres in sensor coordinates (x to the right as seen from the sensor,
// y up, z away from the sensor), confidence in [0, 1] with 0 meaning "not tracked in
// this frame" (the coordinates are then meaningless).
#pragma once

#include <array>
#include <filesystem>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace irl::gesture {

enum class Joint {
  head,
  neck,
  torso,
  left_shoulder,
  left_elbow,
  left_hand,
  right_shoulder,
  right_elbow,
  right_hand,
  left_hip,
  left_knee,
  left_foot,
  right_hip,
  right_knee,
  right_foot,
};

inline constexpr int kJoints = 15;
inline constexpr double kFramesPerSecond = 30;

/// The joint names of the CSV format, in Joint order.
inline constexpr std::array<std::string_view, kJoints> kJointNames = {
    "head",      "neck",           "torso",       "left_shoulder", "left_elbow",
    "left_hand", "right_shoulder", "right_elbow", "right_hand",    "left_hip",
    "left_knee", "left_foot",      "right_hip",   "right_knee",    "right_foot"};

struct JointSample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< metres, sensor coordinates
  double confidence = 0;                               ///< 0: not tracked in this frame
  bool tracked() const { return confidence > 0; }
};

/// One frame: every joint, in Joint order.
struct SkeletonFrame {
  std::array<JointSample, kJoints> joints;
  const JointSample& operator[](Joint j) const { return joints[static_cast<int>(j)]; }
  JointSample& operator[](Joint j) { return joints[static_cast<int>(j)]; }
};

/// A recording: frames in order, frame i at i / 30 s.
struct SkeletonRecording {
  std::vector<SkeletonFrame> frames;
};

/// Reads and checks a skeleton CSV. Every problem (wrong header, a field that is not a
/// number, NaN or infinity, an unknown or repeated joint, a frame missing joints, frames
/// out of order, a confidence outside [0, 1], no frames) is std::invalid_argument naming
/// the file and the line.
SkeletonRecording read_skeleton_csv(const std::filesystem::path& file);

/// Writes `recording` in the format above (confidence with 3 decimals, coordinates in
/// millimetre precision).
void write_skeleton_csv(const std::filesystem::path& file, const SkeletonRecording& recording);

}  // namespace irl::gesture
