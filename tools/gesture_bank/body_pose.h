// The synthetic trainer's body: the whole skeleton at one instant from where the two
// hands are, the upper body's sway and lean; elbows by two-link inverse kinematics so
// that the subject's arm lengths hold.
#pragma once

#include <Eigen/Core>

#include "skeleton.h"
#include "subject.h"

namespace irl::gesture::synth {

/// What moves, in the body frame (subject.h).
struct BodyState {
  Eigen::Vector3d gesturing_hand = Eigen::Vector3d::Zero();
  Eigen::Vector3d idle_hand = Eigen::Vector3d::Zero();
  Eigen::Vector3d sway = Eigen::Vector3d::Zero();  ///< of everything above the feet, metres
};

/// Where the hand of the arm on `side` (the shoulder's x sign) hangs at rest.
Eigen::Vector3d rest_hand(const Subject& subject, double side);

/// The rest position of the shoulder on `side`.
Eigen::Vector3d rest_shoulder(const Subject& subject, double side);

struct Arm {
  Eigen::Vector3d elbow, hand;
};

/// The elbow of a two-link arm reaching from `shoulder` towards `hand`, bent towards
/// `pole` (the side the elbow points to); a hand out of reach is brought back onto the
/// sphere the arm reaches.
Arm solve_arm(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& hand, double upper,
              double fore, const Eigen::Vector3d& pole);

/// The true skeleton (sensor coordinates, every joint tracked with confidence 1). The
/// upper body leans forward when the gesturing hand reaches far out in front, and the
/// shoulder rises a little with a raised arm.
SkeletonFrame pose_skeleton(const Subject& subject, const BodyState& state);

}  // namespace irl::gesture::synth
