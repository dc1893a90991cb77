#include "util/stats.h"

#include <cmath>

namespace irl {

double t_quantile_975(int dof) {
  // Exact values for few degrees of freedom, then the Cornish-Fisher expansion,
  // which is within 1e-4 of the exact quantile from dof 8 on.
  static constexpr double kSmall[] = {0, 12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646};
  if (dof <= 0) return 0;
  if (dof < 8) return kSmall[dof];
  const double z = 1.959963984540054;
  const double n = dof;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

MeanCi mean_ci(std::span<const double> values) {
  MeanCi r;
  const std::size_t n = values.size();
  if (n == 0) return r;
  double sum = 0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(n);
  double squares = 0;
  for (double v : values) squares += (v - r.mean) * (v - r.mean);
  r.std = n > 1 ? std::sqrt(squares / static_cast<double>(n - 1)) : 0;
  const double half =
      n > 1 ? t_quantile_975(static_cast<int>(n - 1)) * r.std / std::sqrt(static_cast<double>(n))
            : 0;
  r.low = r.mean - half;
  r.high = r.mean + half;
  return r;
}

}  // namespace irl
