#include "hand_path.h"

#include <algorithm>

namespace irl::gesture::synth {

double minimum_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 + s * (-15 + 6 * s));
}

void HandPath::to(const Eigen::Vector3d& target, double duration, const Eigen::Vector3d& bow) {
  strokes_.push_back({target, std::max(duration, 1e-3), bow});
  duration_ += strokes_.back().duration;
}

void HandPath::scale_time(double factor) {
  duration_ = 0;
  for (Stroke& s : strokes_) duration_ += (s.duration *= factor);
}

Eigen::Vector3d HandPath::at(double t) const {
  Eigen::Vector3d from = start_;
  for (const Stroke& s : strokes_) {
    if (t < s.duration) {
      const double m = minimum_jerk(std::max(t, 0.0) / s.duration);
      return from + (s.target - from) * m + s.bow * (4 * m * (1 - m));
    }
    t -= s.duration;
    from = s.target;
  }
  return end();
}

}  // namespace irl::gesture::synth
