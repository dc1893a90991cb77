// A synthetic body for the gesture tests: a person standing still in front of the
// sensor, one hand where the test puts it.
#pragma once

#include <Eigen/Core>

#include "skeleton.h"

namespace irl::gesture::test {

/// A person standing 2.5 m in front of the sensor, the right hand (at -x) at `hand`
/// relative to its rest position.
inline SkeletonFrame person(const Eigen::Vector3d& hand = Eigen::Vector3d::Zero()) {
  SkeletonFrame f;
  for (auto& j : f.joints) j = {Eigen::Vector3d(0, -0.3, 2.5), 1.0};
  f[Joint::torso].position = {0, -0.05, 2.5};
  f[Joint::left_shoulder].position = {0.18, 0.2, 2.5};
  f[Joint::right_shoulder].position = {-0.18, 0.2, 2.5};
  f[Joint::left_hand].position = {0.22, -0.35, 2.5};
  f[Joint::right_hand].position = Eigen::Vector3d(-0.22, -0.35, 2.5) + hand;
  return f;
}

}  // namespace irl::gesture::test
