#include "body_pose.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace irl::gesture::synth {

namespace {

/// The elbow points down, back (+z, away from the sensor) and outwards.
Eigen::Vector3d elbow_pole(double side) { return Eigen::Vector3d(0.6 * side, -1.0, 0.5); }

}  // namespace

Eigen::Vector3d rest_shoulder(const Subject& s, double side) {
  return {side * s.shoulder_width / 2, s.shoulder_y(), 0.0};
}

Eigen::Vector3d rest_hand(const Subject& s, double side) {
  return rest_shoulder(s, side) + Eigen::Vector3d(side * 0.04, -0.96 * s.arm_length(), -0.04);
}

Arm solve_arm(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& hand, double upper,
              double fore, const Eigen::Vector3d& pole) {
  Eigen::Vector3d to_hand = hand - shoulder;
  double d = to_hand.norm();
  const Eigen::Vector3d u = d > 1e-9 ? Eigen::Vector3d(to_hand / d) : Eigen::Vector3d(0, -1, 0);
  d = std::clamp(d, std::abs(upper - fore) + 0.05, 0.995 * (upper + fore));
  const double cos_a =
      std::clamp((upper * upper + d * d - fore * fore) / (2 * upper * d), -1.0, 1.0);
  Eigen::Vector3d n = pole - pole.dot(u) * u;
  if (n.norm() < 1e-6) n = u.unitOrthogonal();
  n.normalize();
  Arm arm;
  arm.hand = shoulder + d * u;
  arm.elbow = shoulder + upper * (cos_a * u + std::sqrt(1 - cos_a * cos_a) * n);
  return arm;
}

SkeletonFrame pose_skeleton(const Subject& s, const BodyState& state) {
  const double h = s.height, side = s.hand_side();
  const double hip_y = 0.53 * h, shoulder_y = s.shoulder_y();
  // Reaching beyond 30 cm in front of the body bends the trunk forward, up to 8 cm at
  // the shoulders; the head leans further, the torso centre less.
  const double reach = -state.gesturing_hand.z();
  const double lean = std::min(0.08, 0.35 * std::max(0.0, reach - 0.30));
  auto upper_body = [&](Eigen::Vector3d p) {
    p.z() -= lean * (p.y() - hip_y) / (shoulder_y - hip_y);
    return Eigen::Vector3d(p + state.sway);
  };
  std::array<Eigen::Vector3d, kJoints> body;
  auto at = [&](Joint j) -> Eigen::Vector3d& { return body[static_cast<int>(j)]; };
  at(Joint::head) = upper_body({0, s.head_y(), 0.01});
  at(Joint::neck) = upper_body({0, 0.835 * h, 0.01});
  at(Joint::torso) = upper_body({0, 0.66 * h, 0});
  const double raised = std::max(0.0, (state.gesturing_hand.y() - shoulder_y) / s.arm_length());
  for (double arm_side : {-1.0, 1.0}) {
    const bool gesturing = arm_side == side;
    Eigen::Vector3d shoulder = rest_shoulder(s, arm_side);
    if (gesturing) shoulder.y() += 0.03 * std::min(1.0, raised);
    shoulder = upper_body(shoulder);
    const Eigen::Vector3d hand = gesturing ? state.gesturing_hand : state.idle_hand;
    const Arm arm =
        solve_arm(shoulder, hand + state.sway, s.upper_arm, s.forearm, elbow_pole(arm_side));
    // A person's own right side is at -x as seen from the sensor.
    const bool right = arm_side < 0;
    at(right ? Joint::right_shoulder : Joint::left_shoulder) = shoulder;
    at(right ? Joint::right_elbow : Joint::left_elbow) = arm.elbow;
    at(right ? Joint::right_hand : Joint::left_hand) = arm.hand;
    const double hx = arm_side * s.hip_width / 2;
    at(right ? Joint::right_hip : Joint::left_hip) = Eigen::Vector3d(hx, hip_y, 0) + state.sway;
    at(right ? Joint::right_knee : Joint::left_knee) =
        Eigen::Vector3d(hx, 0.285 * h, -0.01) + 0.5 * state.sway;
    at(right ? Joint::right_foot : Joint::left_foot) = {hx + arm_side * 0.02, 0.04 * h, -0.03};
  }
  SkeletonFrame frame;
  for (int j = 0; j < kJoints; ++j) frame.joints[j] = {to_sensor(s, body[j]), 1.0};
  return frame;
}

}  // namespace irl::gesture::synth
