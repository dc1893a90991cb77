#include "mlp.h"

#include <cmath>

#include "irl/rng.h"

namespace irl::mlp {

Mlp Mlp::random(int inputs, int hidden, int outputs, bool sigmoid_output, std::uint64_t seed) {
  Mlp net{inputs,
          hidden,
          outputs,
          sigmoid_output,
          Eigen::MatrixXd(hidden, inputs + 1),
          Eigen::MatrixXd(outputs, hidden + 1)};
  Rng rng(seed);
  auto fill = [&](Eigen::MatrixXd& w) {
    const double range = 1.0 / std::sqrt(static_cast<double>(w.cols()));
    for (Eigen::Index r = 0; r < w.rows(); ++r)
      for (Eigen::Index c = 0; c < w.cols(); ++c) w(r, c) = (2 * rng.uniform() - 1) * range;
  };
  fill(net.w1);
  fill(net.w2);
  return net;
}

Eigen::VectorXd Mlp::weights() const {
  Eigen::VectorXd w(num_weights());
  const Eigen::Index p1 = w1.size();
  w.head(p1) = w1.reshaped();
  w.tail(w2.size()) = w2.transpose().reshaped();
  return w;
}

void Mlp::set_weights(const Eigen::VectorXd& w) {
  const Eigen::Index p1 = w1.size();
  w1.reshaped() = w.head(p1);
  w2.transpose().reshaped() = w.tail(w2.size());
}

void Mlp::forward(std::span<const float> x, std::span<float> y) const {
  // Column by column: the weight matrices are column-major, so every inner loop
  // runs over contiguous memory.
  double h[kMaxHidden];
  const double* bias1 = w1.col(inputs).data();
  for (int j = 0; j < hidden; ++j) h[j] = bias1[j];
  for (int i = 0; i < inputs; ++i) {
    const double xi = x[static_cast<std::size_t>(i)];
    if (xi == 0) continue;
    const double* column = w1.col(i).data();
    for (int j = 0; j < hidden; ++j) h[j] += column[j] * xi;
  }
  // The logistic units, through portable_exp: glibc's exp and expf give other last
  // bits on CPUs without FMA, and training turns them into other weights.
  for (int j = 0; j < hidden; ++j) h[j] = sigmoid(h[j]);

  double z[kMaxHidden];
  const double* bias2 = w2.col(hidden).data();
  for (int k = 0; k < outputs; ++k) z[k] = bias2[k];
  for (int j = 0; j < hidden; ++j) {
    const double* column = w2.col(j).data();
    for (int k = 0; k < outputs; ++k) z[k] += column[k] * h[j];
  }
  for (int k = 0; k < outputs; ++k)
    y[static_cast<std::size_t>(k)] = static_cast<float>(sigmoid_output ? sigmoid(z[k]) : z[k]);
}

}  // namespace irl::mlp
