// Levenberg-Marquardt training of the perceptron (Hagan and Menhaj 1994): per
// epoch the Jacobian J of the per-output errors gives the step
//   dw = (J^T J + mu I)^-1 J^T e;
// a step that lowers the sum of squared errors is taken and mu divided by a
// factor, a step that does not is refused and mu multiplied by it.
//
// J^T J is never formed from J: with one hidden layer, the rows of J for sample n
// and output k are (d_k u_k kron x) for W1 and d_k h for output k's row of W2, so
// J^T J is assembled from per-sample 30 x 30 and 31 x 31 pieces over the non-zero
// inputs: about 50 million operations an epoch for the cleaning table instead of
// the 5 billion of a dense product of the 4,823 x 1,033 Jacobian.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "mlp.h"

namespace irl::mlp {

struct LmSettings {
  int epochs = 100;
  double mu = 1e-3;       ///< initial damping
  double mu_factor = 10;  ///< mu is divided or multiplied by this
  double mu_max = 1e10;   ///< training stops when mu would exceed this
};

struct LmResult {
  std::vector<double> mse;  ///< mean squared error after each epoch (index 0: before training)
  double mu = 0;            ///< the damping at the end
};

/// Trains `net` on inputs X (samples x inputs) and targets T (samples x outputs).
LmResult train_levenberg_marquardt(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                                   const LmSettings& settings);

/// The mean squared error of `net` over (X, T).
double mean_squared_error(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t);

/// J^T J and J^T e at the current weights (public for the tests, which compare them
/// with a dense Jacobian).
void normal_equations(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                      Eigen::MatrixXd& jtj, Eigen::VectorXd& jte);

}  // namespace irl::mlp
