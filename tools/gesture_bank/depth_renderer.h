// The synthetic trainer's depth sensor: renders a skeleton frame as the depth image a
// Kinect-like sensor would see, so that the depth hand tracker can be trained and
// tested on recordings whose true hand position is known. The body is a union of
// spheres and capsules between the joints (head, neck, three vertical capsules for
// the trunk, upper arms, forearms, hands, thighs, shins, feet), ray-cast per pixel
// over each primitive's projected bounding box and z-buffered. Sensor noise follows
// the Kinect's axial noise model of Nguyen, Izadi and Lovell (3DIMPVT 2012), sigma(z)
// = 1.2 mm + 1.9 mm/m^2 (z - 0.4 m)^2, with holes at depth edges and a few random
// dropouts; deterministic for a seed.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "depth.h"
#include "skeleton.h"

namespace irl::gesture::synth {

/// The image geometry: a Kinect's depth camera at 320x240 (QVGA).
struct DepthCamera {
  Intrinsics intrinsics{285, 285, 160, 120};
  int width = 320, height = 240;
};

/// Radii of the body model, metres (an adult of about 1.75 m). Limb lengths come from
/// the joints themselves.
struct BodyShape {
  double head = 0.105;      ///< sphere at the head joint
  double neck = 0.055;      ///< capsule from the neck to the head
  double trunk = 0.105;     ///< three capsules: each shoulder to its hip, and neck to pelvis
  double upper_arm = 0.05;  ///< shoulder to elbow
  double forearm = 0.037;   ///< elbow to hand
  double hand = 0.045;      ///< sphere at the hand joint (the palm centre)
  double thigh = 0.075;     ///< hip to knee
  double shin = 0.055;      ///< knee to foot
  double foot = 0.05;       ///< capsule from the foot joint 12 cm forwards (towards -z)
};

/// What the sensor adds to the true depth. All of it can be switched off with enabled.
struct DepthNoise {
  bool enabled = true;
  double sigma_mm = 1.2;         ///< axial noise at 0.4 m ...
  double sigma_mm_per_m2 = 1.9;  ///< ... growing with (z - 0.4 m)^2
  double edge_holes = 0.4;       ///< chance that a pixel at a depth edge has no reading
  double edge_jump_mm = 50;      ///< a depth edge: neighbours this much apart
  double dropouts = 0.002;       ///< chance that any pixel has no reading
};

struct DepthRenderOptions {
  DepthCamera camera;
  BodyShape body;
  DepthNoise noise;
  /// A wall facing the sensor at this depth (metres) behind the person, as in a room;
  /// 0 leaves the background without readings (depth 0).
  double wall_m = 4.0;
  std::uint64_t seed = 1;  ///< of the noise; frame i of a recording uses (seed, i)
};

/// The depth image (CV_16UC1, millimetres, 0 = no reading) of the body posed by
/// `frame`. Every joint is rendered at its position whatever its confidence: pass the
/// true (noise-free) skeleton. Joints must lie in front of the sensor (z > 0.2 m);
/// primitives nearer than that are left out. `frame_index` picks the noise.
cv::Mat render_depth(const SkeletonFrame& frame, const DepthRenderOptions& options = {},
                     std::uint64_t frame_index = 0);

/// Every frame of `recording` rendered (frame i with noise (seed, i)), with the camera's
/// intrinsics: what write_depth_recording stores.
DepthRecording render_depth_recording(const SkeletonRecording& recording,
                                      const DepthRenderOptions& options = {});

}  // namespace irl::gesture::synth
