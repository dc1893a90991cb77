#include "schur_solve.h"

#include "fixed_order.h"

namespace irl::mlp {

void SchurSolver::prepare(const NormalBlocks& blocks) {
  blocks_ = &blocks;
  const int hb = blocks.hidden + 1, outputs = blocks.outputs;
  const Eigen::Index p1 = blocks.b.rows();
  const std::size_t n = blocks.a.size();
  lambda_.resize(n);
  q_.resize(n);
  g_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(blocks.a[k]);
    lambda_[k] = eig.eigenvalues();
    q_[k] = eig.eigenvectors();
    g_[k].noalias() = q_[k].transpose() * (blocks.shared ? blocks.e : blocks.c[k]);
  }
  gamma_.resize(hb, outputs);
  for (int k = 0; k < outputs; ++k)
    gamma_.col(k).noalias() =
        q_[blocks.shared ? 0 : static_cast<std::size_t>(k)].transpose() *
        blocks.g.segment(p1 + k * hb, hb);
  if (blocks.shared) omega_.noalias() = blocks.w2.transpose() * blocks.w2;
}

bool SchurSolver::solve(double mu, Eigen::VectorXd& dw, SchurWork& work) const {
  Eigen::MatrixXd &s = work.s, &scaled = work.scaled, &product = work.product;
  Eigen::VectorXd &rhs = work.rhs, &v = work.v;
  const NormalBlocks& nb = *blocks_;
  const int hidden = nb.hidden, hb = hidden + 1, outputs = nb.outputs;
  const Eigen::Index p1 = nb.b.rows(), inputs = p1 / hidden;
  for (const auto& l : lambda_)
    if ((l.array() + mu).minCoeff() <= 0) return false;
  dw.resize(p1 + outputs * hb);
  // D_k = (L_k + mu)^-1; rhs = g1 - sum_k G_k^T D_k gamma_k.
  Eigen::MatrixXd dgamma(hb, outputs);
  for (int k = 0; k < outputs; ++k)
    dgamma.col(k) = gamma_.col(k).cwiseQuotient(
        (lambda_[nb.shared ? 0 : static_cast<std::size_t>(k)].array() + mu).matrix());
  s = nb.b;
  s.diagonal().array() += mu;
  rhs = nb.g.head(p1);
  if (nb.shared) {
    // sum_k C_k^T D C_k = (G^T D G) o (1 1^T kron W^T W), G = Q^T E.
    // product = -(G^T D G), lower triangle, in fixed_order.h's fixed order.
    const Eigen::ArrayXd root = (lambda_[0].array() + mu).rsqrt();
    scaled.noalias() = g_[0].transpose() * root.matrix().asDiagonal();  // p1 x hb
    product.resize(p1, p1);
    subtract_gram_lower(scaled.data(), static_cast<int>(p1), hb, static_cast<int>(p1),
                        product.data(), static_cast<int>(p1), true);
    for (Eigen::Index c = 0; c < inputs; ++c) {
      s.block(c * hidden, c * hidden, hidden, hidden).triangularView<Eigen::Lower>() +=
          product.block(c * hidden, c * hidden, hidden, hidden).cwiseProduct(omega_);
      for (Eigen::Index r = c + 1; r < inputs; ++r)
        s.block(r * hidden, c * hidden, hidden, hidden) +=
            product.block(r * hidden, c * hidden, hidden, hidden).cwiseProduct(omega_);
    }
    // G_k^T v = (1 kron w_k) o (G^T v).
    const Eigen::MatrixXd back = g_[0].transpose() * dgamma;  // p1 x outputs
    for (int j = 0; j < outputs; ++j)
      for (Eigen::Index i = 0; i < inputs; ++i)
        rhs.segment(i * hidden, hidden) -=
            back.col(j).segment(i * hidden, hidden).cwiseProduct(nb.w2.row(j).transpose());
  } else {
    for (int k = 0; k < outputs; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const Eigen::ArrayXd root = (lambda_[kk].array() + mu).rsqrt();
      scaled.noalias() = g_[kk].transpose() * root.matrix().asDiagonal();  // p1 x hb
      subtract_gram_lower(scaled.data(), static_cast<int>(p1), hb, static_cast<int>(p1),
                          s.data(), static_cast<int>(s.outerStride()), false);
      rhs.noalias() -= g_[kk].transpose() * dgamma.col(k);
    }
  }
  if (!cholesky_lower(s.data(), static_cast<int>(p1), static_cast<int>(s.outerStride())))
    return false;
  dw.head(p1) = rhs;
  s.triangularView<Eigen::Lower>().solveInPlace(dw.head(p1));
  s.triangularView<Eigen::Lower>().adjoint().solveInPlace(dw.head(p1));
  // dw2_k = Q_k D_k (gamma_k - G_k dw1).
  v.resize(p1);
  for (int k = 0; k < outputs; ++k) {
    const auto kk = static_cast<std::size_t>(nb.shared ? 0 : k);
    if (nb.shared) {
      for (Eigen::Index i = 0; i < inputs; ++i)
        v.segment(i * hidden, hidden) =
            dw.segment(i * hidden, hidden).cwiseProduct(nb.w2.row(k).transpose());
    } else {
      v = dw.head(p1);
    }
    const Eigen::VectorXd y = (gamma_.col(k) - g_[kk] * v)
                                  .cwiseQuotient((lambda_[kk].array() + mu).matrix());
    dw.segment(p1 + k * hb, hb).noalias() = q_[kk] * y;
  }
  return true;
}

}  // namespace irl::mlp
