// Levenberg-Marquardt training of the perceptron (Hagan and Menhaj 1994): per
// epoch the Jacobian J of the per-output errors gives the step
//   dw = (J^T J + mu I)^-1 J^T e;
// a step that lowers the sum of squared errors is taken and mu divided by a
// factor, a step that does not is refused and mu multiplied by it (docs/affordance.md).
//
// J is never formed: with one hidden layer, the rows of J for sample n and output k
// are (x kron u_k) for W1 and d_k h for output k's row of W2, so J^T J is assembled in
// blocks from per-sample pieces over the non-zero inputs. Output k's row of W2 meets
// no other output's row in J^T J: those blocks are eliminated (schur_solve.h), and
// each damped solve is a Cholesky factorisation over W1's weights only.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "mlp.h"

namespace irl::mlp {

/// The trainer's arithmetic: raised whenever the same inputs would give other bits (2:
/// the damped solve through fixed_order.h instead of Eigen's LLT). Part of the names of
/// cached networks, so that a cache never holds another trainer's weights.
constexpr int kTrainerRevision = 2;

struct LmSettings {
  int epochs = 100;
  double mu = 1e-3;       ///< initial damping
  double mu_factor = 10;  ///< mu is divided or multiplied by this
  double mu_max = 1e10;   ///< training stops when mu would exceed this
  /// Solve the damping a refusal would try next (mu times the factor) on a second
  /// thread while mu's trial runs: the same decisions and weights as one trial after
  /// another, in less wall time when trials are refused (most epochs here). The second
  /// thread also assembles half of J^T J's hidden-layer blocks.
  bool parallel_trials = true;
};

/// Where the training time went, in seconds of CPU time of the threads that ran each
/// phase (parallel trials: both threads, the unused trials included).
struct LmSeconds {
  double jacobian = 0;  ///< forward passes and per-sample derivatives
  double normal = 0;    ///< assembling J^T J and J^T e
  double solve = 0;     ///< the damped solves (the Schur elimination included)
  double error = 0;     ///< the error of each trial step
};

struct LmResult {
  std::vector<double> mse;  ///< mean squared error after each epoch (index 0: before training)
  double mu = 0;            ///< the damping at the end
  int trials = 0;           ///< damped solves, taken steps and refused ones
  int unused_trials = 0;    ///< parallel trials solved but not needed (the step before was taken)
  LmSeconds seconds;
};

/// Trains `net` on inputs X (samples x inputs) and targets T (samples x outputs).
LmResult train_levenberg_marquardt(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                                   const LmSettings& settings);

/// The mean squared error of `net` over (X, T).
double mean_squared_error(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t);

/// What the rows of J for each sample are made of, one column per sample.
struct SampleDerivatives {
  Eigen::MatrixXd h;  ///< (hidden + 1) x samples: hidden outputs, the bias 1 last
  Eigen::MatrixXd s;  ///< hidden x samples: the slopes h (1 - h)
  Eigen::MatrixXd d;  ///< outputs x samples: dy/dz, 1 for linear outputs
  Eigen::MatrixXd e;  ///< outputs x samples: the errors t - y
};

/// The forward passes of every sample, keeping what J needs.
void sample_derivatives(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                        SampleDerivatives& out);

/// J^T J and J^T e in blocks, the weights ordered as Mlp::weights() (W1, then W2 by rows):
///   [ B    C^T ]   B: W1 x W1 (lower triangle only),
///   [ C    A   ]   A = diag(A_0 .. A_K-1): W2 row k x W2 row k, C_k: W2 row k x W1.
/// With linear outputs every A_k is H^T H (held once) and C_k = E diag(1 kron W2(k, :)),
/// with the same E.
struct NormalBlocks {
  int hidden = 0, outputs = 0;
  bool shared = false;               ///< linear outputs: one A and one E for all k
  Eigen::MatrixXd b;                 ///< p1 x p1
  std::vector<Eigen::MatrixXd> a;    ///< (hidden + 1) x (hidden + 1), `outputs` of them or 1
  std::vector<Eigen::MatrixXd> c;    ///< C_k: (hidden + 1) x p1, `outputs` of them (none when shared)
  Eigen::MatrixXd e;                 ///< shared: E, (hidden + 1) x p1
  Eigen::MatrixXd w2;                ///< shared: W2 without its bias column
  Eigen::VectorXd g;                 ///< J^T e, all weights
};

/// C_k, formed (from E and W2 when the blocks are shared).
Eigen::MatrixXd coupling(const NormalBlocks& blocks, int k);

/// The blocks of J^T J and J^T e from the per-sample derivatives; with `threads` 2 (linear
/// outputs), B's blocks are shared with a second thread, whose CPU seconds are added to
/// `helper_seconds`. The same bits either way.
void normal_blocks(const Mlp& net, const Eigen::MatrixXd& x, const SampleDerivatives& sd,
                   NormalBlocks& out, int threads = 1, double* helper_seconds = nullptr);

/// The whole J^T J and J^T e at the current weights (for the tests, which compare them
/// with a dense Jacobian, and the Schur solve with the dense one).
void normal_equations(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                      Eigen::MatrixXd& jtj, Eigen::VectorXd& jte);

}  // namespace irl::mlp
