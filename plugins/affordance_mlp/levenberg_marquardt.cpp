#include "levenberg_marquardt.h"

namespace irl::mlp {

namespace {

/// The forward pass of one sample, keeping what the Jacobian needs.
struct Activations {
  Eigen::VectorXd h;  ///< hidden outputs with the bias 1 appended
  Eigen::VectorXd y;  ///< outputs
  Eigen::VectorXd d;  ///< dy/dz per output: 1, or y (1 - y) for sigmoid outputs
};

void forward(const Mlp& net, const Eigen::Ref<const Eigen::VectorXd>& x, Activations& a) {
  a.h.resize(net.hidden + 1);
  a.h.head(net.hidden) =
      (net.w1.leftCols(net.inputs) * x + net.w1.col(net.inputs)).unaryExpr([](double v) {
        return sigmoid(v);
      });
  a.h(net.hidden) = 1;
  a.y = net.w2 * a.h;
  a.d.setOnes(net.outputs);
  if (net.sigmoid_output) {
    a.y = a.y.unaryExpr([](double v) { return sigmoid(v); });
    a.d = a.y.array() * (1 - a.y.array());
  }
}

}  // namespace

double mean_squared_error(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t) {
  Activations a;
  double sse = 0;
  for (Eigen::Index n = 0; n < x.rows(); ++n) {
    forward(net, x.row(n).transpose(), a);
    sse += (t.row(n).transpose() - a.y).squaredNorm();
  }
  return sse / static_cast<double>(x.rows() * t.cols());
}

void normal_equations(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                      Eigen::MatrixXd& jtj, Eigen::VectorXd& jte) {
  // Weight (j, i) of W1 is parameter i * hidden + j: the W1 x W1 block for inputs
  // (i, i') is then one contiguous hidden x hidden block of J^T J.
  const int in = net.inputs + 1, hidden = net.hidden, hb = net.hidden + 1, outputs = net.outputs;
  const int p1 = hidden * in, p = net.num_weights();
  jtj.setZero(p, p);
  jte.setZero(p);
  Activations a;
  Eigen::MatrixXd u(outputs, hidden);  // u(k, j) = d_k W2(k, j) h_j (1 - h_j)
  Eigen::MatrixXd m(hidden, hidden);
  std::vector<int> nz;
  std::vector<double> xv;
  for (Eigen::Index n = 0; n < x.rows(); ++n) {
    forward(net, x.row(n).transpose(), a);
    const Eigen::VectorXd e = t.row(n).transpose() - a.y;
    nz.clear();
    xv.clear();
    for (int i = 0; i < in; ++i) {
      const double v = i < net.inputs ? x(n, i) : 1.0;
      if (v != 0) nz.push_back(i), xv.push_back(v);
    }
    const Eigen::ArrayXd slope = a.h.head(hidden).array() * (1 - a.h.head(hidden).array());
    u = (a.d.asDiagonal() * net.w2.leftCols(hidden)) * slope.matrix().asDiagonal();
    m.noalias() = u.transpose() * u;
    const Eigen::VectorXd ue = u.transpose() * e;  // sum_k e_k d_k W2(k, j) h'_j
    const std::size_t nnz = nz.size();
    // W1 x W1: M kron (x x^T) over the non-zero inputs, lower triangle of blocks.
    for (std::size_t c = 0; c < nnz; ++c)
      for (std::size_t r = c; r < nnz; ++r)
        jtj.block(nz[r] * hidden, nz[c] * hidden, hidden, hidden) += (xv[r] * xv[c]) * m;
    for (int k = 0; k < outputs; ++k) {
      const int row0 = p1 + k * hb;
      const double dk = a.d(k);
      // W2 row k x W2 row k: d_k^2 h h^T (rows of different outputs do not interact).
      jtj.block(row0, row0, hb, hb).noalias() += (dk * dk) * a.h * a.h.transpose();
      jte.segment(row0, hb) += (e(k) * dk) * a.h;
      // W2 row k x W1 column i: d_k x_i h u_k^T.
      for (std::size_t r = 0; r < nnz; ++r)
        jtj.block(row0, nz[r] * hidden, hb, hidden).noalias() += (dk * xv[r]) * a.h * u.row(k);
    }
    for (std::size_t r = 0; r < nnz; ++r) jte.segment(nz[r] * hidden, hidden) += xv[r] * ue;
  }
  // Only the lower triangle was assembled (blocks r >= c, and W2 x W1); mirror it.
  jtj.triangularView<Eigen::StrictlyUpper>() = jtj.transpose();
}

LmResult train_levenberg_marquardt(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                                   const LmSettings& settings) {
  LmResult result;
  double mse = mean_squared_error(net, x, t);
  result.mse.push_back(mse);
  double mu = settings.mu;
  Eigen::MatrixXd jtj, damped;
  Eigen::VectorXd jte;
  bool converged = false;
  for (int epoch = 0; epoch < settings.epochs && !converged; ++epoch) {
    normal_equations(net, x, t, jtj, jte);
    const Eigen::VectorXd w = net.weights();
    while (true) {
      damped = jtj;
      damped.diagonal().array() += mu;
      // In place: the damped matrix is factored where it stands, without a copy.
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(damped);
      if (llt.info() == Eigen::Success) {
        net.set_weights(w + llt.solve(jte));
        const double trial = mean_squared_error(net, x, t);
        if (trial < mse) {
          mse = trial;
          mu = std::max(mu / settings.mu_factor, 1e-300);
          break;
        }
      }
      mu *= settings.mu_factor;
      if (mu > settings.mu_max) {  // no step lowers the error any more
        net.set_weights(w);
        converged = true;
        break;
      }
    }
    result.mse.push_back(mse);
  }
  result.mu = mu;

  return result;
}

}  // namespace irl::mlp
