// The damped Levenberg-Marquardt step (J^T J + mu I) dw = J^T e with the output
// layer's weights eliminated (docs/affordance.md). In the blocks of NormalBlocks,
//   S(mu) = B + mu I - sum_k C_k^T (A_k + mu I)^-1 C_k        (the Schur complement)
//   S(mu) dw1 = g1 - sum_k C_k^T (A_k + mu I)^-1 g2_k
//   dw2_k = (A_k + mu I)^-1 (g2_k - C_k dw1),
// so each solve factors a matrix over the hidden layer's weights only. The A_k are
// small (hidden + 1 square): their eigen-decompositions A_k = Q_k L_k Q_k^T, made once
// per epoch, give (A_k + mu I)^-1 = Q_k (L_k + mu)^-1 Q_k^T for every damping tried.
// With linear outputs all A_k are one A, C_k = E diag(1 kron w_k) (w_k: row k of W2
// without its bias), and the sum is (E'^T D E') o (1 1^T kron W^T W) with E' = Q^T E:
// a rank hidden + 1 product instead of one of rank outputs x (hidden + 1). That product
// and the factorisation of S are fixed_order.h's, the same bits with or without AVX2.
#pragma once

#include <Eigen/Dense>

#include "levenberg_marquardt.h"

namespace irl::mlp {

/// What one damped solve writes: the Schur complement and work space. Two solves with
/// their own SchurWork may run at once on one prepared SchurSolver.
struct SchurWork {
  Eigen::MatrixXd s, scaled, product;
  Eigen::VectorXd rhs, v;
};

class SchurSolver final {
 public:
  /// Decomposes the output blocks and projects the coupling: once per J^T J. The
  /// blocks are used, not copied: they must outlive the solves.
  void prepare(const NormalBlocks& blocks);
  /// dw for damping mu (W1's weights, then W2's); false when the damped matrix is not
  /// positive definite (Levenberg-Marquardt then raises mu).
  bool solve(double mu, Eigen::VectorXd& dw) { return solve(mu, dw, work_); }
  /// The same with the caller's work space: reads only what prepare() made.
  bool solve(double mu, Eigen::VectorXd& dw, SchurWork& work) const;

 private:
  const NormalBlocks* blocks_ = nullptr;
  std::vector<Eigen::VectorXd> lambda_;  ///< eigenvalues of each A_k (one when shared)
  std::vector<Eigen::MatrixXd> q_;       ///< eigenvectors of each A_k
  std::vector<Eigen::MatrixXd> g_;       ///< Q_k^T C_k (one Q^T E when shared)
  Eigen::MatrixXd gamma_;                ///< column k: Q_k^T g2_k
  Eigen::MatrixXd omega_;                ///< shared: W^T W
  SchurWork work_;                       ///< for solve(mu, dw)
};

}  // namespace irl::mlp
