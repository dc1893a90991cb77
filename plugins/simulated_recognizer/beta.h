// A Beta distribution given by its mean and standard deviation, drawn with irl::Rng
// (two Gamma draws, Marsaglia and Tsang 2000, from Marsaglia's polar normals) and the
// portable log and exp, so that the same seed gives the same bits on every machine and
// C++ library: the confidence a simulated recogniser gives its right and wrong answers.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "irl/portable_math.h"
#include "irl/rng.h"

namespace irl::simulated {

/// Beta(alpha, beta) with mean m = alpha / (alpha + beta) and standard deviation sd; sd 0
/// is the point m. Valid when 0 <= m <= 1 and sd * sd < m (1 - m), or sd == 0.
struct Beta {
  double mean = 0.5, sd = 0;

  /// Why (mean, sd) is no Beta distribution, or nothing when it is one.
  std::optional<std::string> problem() const {
    if (!(mean >= 0 && mean <= 1)) return "the mean must be in [0, 1]";
    if (!(sd >= 0)) return "the standard deviation must be >= 0";
    if (sd > 0 && !(sd * sd < mean * (1 - mean)))
      return "a Beta distribution of mean m has a standard deviation under sqrt(m (1 - m))";
    return std::nullopt;
  }

  double draw(Rng& rng) const {
    if (sd == 0) return mean;
    const double k = mean * (1 - mean) / (sd * sd) - 1;  // alpha + beta
    const double x = gamma(mean * k, rng), y = gamma((1 - mean) * k, rng);
    return x + y > 0 ? x / (x + y) : mean;
  }

 private:
  static double normal(Rng& rng) {  // Marsaglia's polar method: no trigonometry
    for (;;) {
      const double u = 2 * rng.uniform() - 1, v = 2 * rng.uniform() - 1, s = u * u + v * v;
      if (s > 0 && s < 1) return u * std::sqrt(-2.0 * portable_log(s) / s);
    }
  }
  /// Gamma(shape, 1), shape > 0.
  static double gamma(double shape, Rng& rng) {
    if (shape < 1) {  // Gamma(a) = Gamma(a + 1) U^(1/a)
      const double u = 1.0 - rng.uniform();
      return gamma(shape + 1, rng) * portable_exp(portable_log(u) / shape);
    }
    const double d = shape - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
    for (;;) {
      double x, v;
      do {
        x = normal(rng);
        v = 1.0 + c * x;
      } while (v <= 0);
      v = v * v * v;
      const double u = 1.0 - rng.uniform();
      if (portable_log(u) < 0.5 * x * x + d - d * v + d * portable_log(v)) return d * v;
    }
  }
};

}  // namespace irl::simulated
