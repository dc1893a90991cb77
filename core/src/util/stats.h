// Means with 95% confidence intervals over agents (Student's t).
#pragma once

#include <span>

namespace irl {

struct MeanCi {
  double mean = 0;
  double std = 0;  ///< sample standard deviation
  double low = 0;  ///< 95% confidence interval of the mean
  double high = 0;
};

/// Two-sided 95% quantile of Student's t with `dof` degrees of freedom.
double t_quantile_975(int dof);

/// Mean, standard deviation and 95% interval of the mean of `values`.
MeanCi mean_ci(std::span<const double> values);

}  // namespace irl
