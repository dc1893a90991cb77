#include "gestures.h"

#include <algorithm>
#include <cmath>

#include "body_pose.h"
#include "random.h"

namespace irl::gesture::synth {

namespace {

using Eigen::Vector3d;

/// What every gesture's plan needs: the subject's measures and the take's draws.
struct Planner {
  Planner(const Subject& subject, double take_tempo, Rng& take_rng)
      : s(subject), tempo(take_tempo), rng(take_rng) {}
  const Subject& s;
  double tempo;
  Rng& rng;
  double g = s.hand_side(), A = s.amplitude, L = s.arm_length();
  Vector3d shoulder = rest_shoulder(s, g), rest = rest_hand(s, g);

  double u(double lo, double hi) { return uniform(rng, lo, hi); }
  /// A stroke's duration at this take's tempo, jittered.
  double d(double seconds) { return seconds * u(0.85, 1.15) / tempo; }
  Vector3d jitter(double sigma) { return sigma * Vector3d(normal(rng), normal(rng), normal(rng)); }
  /// How far in front of the body the hand reaches at (dx, dy) from the shoulder, with
  /// the arm nearly straight; the trunk's forward lean (body_pose.cpp) adds some cm.
  double forward_reach(double dx, double dy) const {
    const double arm = std::sqrt(std::max(0.0, std::pow(0.95 * L, 2) - dx * dx - dy * dy));
    return arm + std::min(0.05, 0.35 * std::max(0.0, arm - 0.30));
  }
  /// Raising or lowering the arm swings the hand out to the side on the way.
  Vector3d outward() { return {g * u(0.03, 0.07), 0, -u(0.0, 0.04)}; }

  HandPath point(double dir);
  HandPath beckon();
  HandPath grasp();
  HandPath place();
  HandPath wipe();
  HandPath wave();
  HandPath idle();
  HandPath talk();
  HandPath scratch();
  HandPath cross();
  HandPath reach();
  HandPath wander();
};

HandPath Planner::point(double dir) {
  HandPath path(rest);
  const bool own_side = dir == g;
  const double reach = std::clamp(u(0.78, 0.92) * std::sqrt(A), 0.65, 0.97);
  const Vector3d direction = own_side ? Vector3d(dir, u(-0.10, 0.15), -u(0.25, 0.50))
                                      : Vector3d(0.75 * dir, u(-0.15, 0.05), -u(0.55, 0.75));
  const Vector3d target = shoulder + L * reach * direction.normalized() + jitter(0.015);
  if (rng.bernoulli(0.5)) {  // a sweep across the front of the body
    const Vector3d from(-dir * u(0.02, 0.12) + g * 0.06, s.chest_y() + u(-0.04, 0.04),
                        -u(0.28, 0.36));
    path.to(from, d(0.5), outward());
    const int sweeps = uniform_int(rng, 1, 2);
    for (int i = 0; i < sweeps; ++i) {
      if (i > 0) path.to(from + Vector3d(dir * 0.12, 0, 0) + jitter(0.01), d(0.35));
      path.to(target + jitter(0.01), d(0.38), Vector3d(0, u(0.0, 0.05), -u(0.0, 0.04)));
    }
    path.hold(d(0.25));
  } else {  // pointing, maybe with a beat towards the direction
    path.to(target, d(0.6), outward());
    path.hold(d(0.5));
    if (rng.bernoulli(0.4)) {
      path.to(target - Vector3d(dir * 0.07, 0, 0), d(0.18));
      path.to(target + jitter(0.005), d(0.18));
    }
    path.hold(d(0.15));
  }
  path.to(rest, d(0.6), outward());
  return path;
}

HandPath Planner::beckon() {
  HandPath path(rest);
  const Vector3d front(g * (s.shoulder_width / 2 - u(0.02, 0.08)), s.chest_y() + u(-0.05, 0.05),
                       -u(0.30, 0.40) * std::sqrt(A));
  path.to(front, d(0.5), outward());
  const int strokes = uniform_int(rng, 2, 3);
  const double depth = u(0.12, 0.20) * A;
  for (int i = 0; i < strokes; ++i) {
    path.to(front + Vector3d(0, 0.03, depth) + jitter(0.008), d(0.22));
    path.to(front + jitter(0.008), d(0.25));
  }
  path.hold(d(0.1));
  path.to(rest, d(0.55), outward());
  return path;
}

HandPath Planner::grasp() {
  HandPath path(rest);
  Vector3d object(g * (s.shoulder_width / 2 - u(0.03, 0.09)), s.table_y() + u(-0.04, 0.04), 0);
  const double dy = shoulder.y() - object.y(), dx = object.x() - shoulder.x();
  object.z() = -std::min(forward_reach(dx, dy), u(0.38, 0.50) * std::sqrt(A));
  path.to(object, d(0.65), Vector3d(g * 0.04, 0.03, 0));
  path.hold(d(0.2));
  path.to(object + Vector3d(0, -0.015, 0.01), d(0.15));  // closing the hand on the object
  path.hold(d(0.15));
  const Vector3d pulled(g * s.shoulder_width / 2, s.table_y() + u(0.05, 0.10), -u(0.10, 0.16));
  path.to(pulled, d(0.45));
  path.hold(d(0.15));
  path.to(rest, d(0.55));
  return path;
}

HandPath Planner::place() {
  HandPath path(rest);
  const Vector3d above(g * (s.shoulder_width / 2 - u(0.04, 0.10)), s.chest_y() + u(0.0, 0.06),
                       -u(0.30, 0.38));
  path.to(above, d(0.5), outward());
  path.hold(d(0.15));
  const Vector3d down = above + Vector3d(0, -u(0.24, 0.34) * A, -u(0.0, 0.04)) + jitter(0.01);
  path.to(down, d(0.45));
  path.hold(d(0.3));
  if (rng.bernoulli(0.3)) {  // a second, shorter push
    path.to(down + Vector3d(0, 0.08, 0), d(0.25));
    path.to(down + Vector3d(0, -0.01, 0), d(0.3));
    path.hold(d(0.15));
  }
  path.to(rest, d(0.55));
  return path;
}

HandPath Planner::wipe() {
  HandPath path(rest);
  Vector3d centre(g * (s.shoulder_width / 2 - u(0.08, 0.16)), s.table_y() + u(-0.03, 0.03), 0);
  const Vector3d half(g * u(0.13, 0.22) * A, 0, 0);
  // Not so far forward that the stroke's far end is out of reach.
  const double dy = shoulder.y() - centre.y();
  const double dx = std::max(std::abs(centre.x() + half.x() - shoulder.x()),
                             std::abs(centre.x() - half.x() - shoulder.x()));
  centre.z() = -std::min(forward_reach(dx, dy), u(0.32, 0.42));
  const int strokes = uniform_int(rng, 2, 4);
  path.to(centre + half, d(0.5), outward());
  for (int i = 0; i < strokes; ++i) {
    path.to(centre - half + jitter(0.01), d(0.28), Vector3d(0, 0, -u(0.0, 0.03)));
    path.to(centre + half + jitter(0.01), d(0.28), Vector3d(0, 0, u(0.0, 0.03)));
  }
  path.hold(d(0.1));
  path.to(rest, d(0.55));
  return path;
}

HandPath Planner::wave() {
  HandPath path(rest);
  const Vector3d up(g * (s.shoulder_width / 2 + u(0.0, 0.10)), s.head_y() + u(0.12, 0.24),
                    -u(0.04, 0.14));
  const Vector3d half(g * u(0.09, 0.16) * A, 0, 0);
  const int waves = uniform_int(rng, 2, 4);
  path.to(up + half, d(0.55), Vector3d(g * 0.08, 0, -0.05));
  // The hand swings about the elbow: highest when the forearm is upright, mid-wave.
  for (int i = 0; i < waves; ++i) {
    path.to(up - half + jitter(0.008), d(0.21), Vector3d(0, 0.03, 0));
    path.to(up + half + jitter(0.008), d(0.21), Vector3d(0, 0.03, 0));
  }
  path.to(rest, d(0.65), Vector3d(g * 0.10, 0, -0.05));
  return path;
}

HandPath Planner::idle() {
  HandPath path(rest);
  const int drifts = uniform_int(rng, 3, 5);
  for (int i = 0; i < drifts; ++i) path.to(rest + jitter(u(0.015, 0.035)), d(u(0.5, 0.9)));
  path.to(rest, d(0.5));
  return path;
}

HandPath Planner::talk() {
  HandPath path(rest);
  const Vector3d front(g * (s.shoulder_width / 2 - u(0.05, 0.15)),
                       u(s.table_y() + 0.05, s.chest_y()), -u(0.20, 0.32));
  path.to(front, d(0.5), outward());
  const int strokes = uniform_int(rng, 4, 7);
  for (int i = 0; i < strokes; ++i) path.to(front + jitter(u(0.03, 0.07)), d(u(0.2, 0.4)));
  path.to(rest, d(0.55), outward());
  return path;
}

HandPath Planner::scratch() {
  HandPath path(rest);
  const Vector3d side(g * u(0.08, 0.12), s.head_y() + u(-0.06, 0.04), -u(0.02, 0.08));
  path.to(side, d(0.7), Vector3d(g * 0.10, 0, -0.06));
  const int rubs = uniform_int(rng, 3, 5);
  for (int i = 0; i < rubs; ++i) {
    path.to(side + Vector3d(0, 0.02, 0) + jitter(0.005), d(0.15));
    path.to(side + jitter(0.005), d(0.15));
  }
  path.to(rest, d(0.7), Vector3d(g * 0.10, 0, -0.06));
  return path;
}

HandPath Planner::cross() {
  HandPath path(rest);
  const Vector3d shoulder_across(-g * s.shoulder_width * u(0.25, 0.45), s.chest_y() + u(-0.06, 0.04),
                                 -u(0.10, 0.16));
  path.to(shoulder_across, d(0.7), Vector3d(0, 0.02, -0.08));
  path.hold(d(u(0.6, 1.2)));
  path.to(rest, d(0.7), Vector3d(0, 0.02, -0.08));
  return path;
}

HandPath Planner::reach() {
  HandPath path(rest);
  const Vector3d direction(g * u(0.5, 0.9), u(0.3, 0.8), -u(0.2, 0.6));
  const Vector3d shelf = shoulder + 0.9 * L * direction.normalized();
  path.to(shelf, d(u(0.9, 1.3)), outward());
  path.hold(d(u(0.3, 0.6)));
  path.to(shelf + Vector3d(0, -0.02, 0.03), d(0.2));
  path.to(rest, d(u(0.9, 1.2)), outward());
  return path;
}

HandPath Planner::wander() {
  HandPath path(rest);
  const int points = uniform_int(rng, 2, 4);
  for (int i = 0; i < points; ++i) {
    // Anywhere in front of the body within reach, the hand never behind the trunk.
    const Vector3d direction(normal(rng), normal(rng), -std::abs(normal(rng)) - 0.3);
    path.to(shoulder + u(0.4, 0.9) * L * direction.normalized(), d(u(0.4, 0.8)));
  }
  path.to(rest, d(0.7));
  return path;
}

}  // namespace

HandPath plan_gesture(Gesture gesture, const Subject& subject, double tempo, Rng& rng) {
  Planner p(subject, tempo, rng);
  switch (gesture) {
    case Gesture::go_left:
      return p.point(-1);
    case Gesture::go_right:
      return p.point(1);
    case Gesture::go_home:
      return p.beckon();
    case Gesture::grasp:
      return p.grasp();
    case Gesture::place:
      return p.place();
    case Gesture::wipe:
      return p.wipe();
    case Gesture::abort:
      return p.wave();
    case Gesture::idle:
      return p.idle();
    case Gesture::talk:
      return p.talk();
    case Gesture::scratch:
      return p.scratch();
    case Gesture::cross:
      return p.cross();
    case Gesture::reach:
      return p.reach();
    case Gesture::wander:
      return p.wander();
  }
  return HandPath(p.rest);
}

}  // namespace irl::gesture::synth
