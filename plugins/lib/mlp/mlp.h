// A multi-layer perceptron with one sigmoid hidden layer (docs/method.md section 4):
//   y = g(W2 [sigmoid(W1 [x; 1]); 1]),  g linear or sigmoid,
// the weights as two Eigen matrices (biases in the last column).
#pragma once

#include "irl/portable_math.h"
#include <cstdint>
#include <span>

#include <Eigen/Dense>

namespace irl::mlp {

/// The widest layer (inputs, hidden units, outputs) forward() handles.
inline constexpr int kMaxHidden = 1024;

struct Mlp {
  int inputs = 0, hidden = 0, outputs = 0;
  bool sigmoid_output = false;
  Eigen::MatrixXd w1;  ///< hidden x (inputs + 1)
  Eigen::MatrixXd w2;  ///< outputs x (hidden + 1)

  /// Weights drawn uniformly in +-1/sqrt(fan-in) from `seed`.
  static Mlp random(int inputs, int hidden, int outputs, bool sigmoid_output, std::uint64_t seed);

  /// Number of weights (biases included).
  int num_weights() const { return hidden * (inputs + 1) + outputs * (hidden + 1); }
  /// All weights as one vector: W1 column by column (weight (j, i) at i * hidden + j),
  /// then W2 row by row (weight (k, j) after W1 at k * (hidden + 1) + j).

  Eigen::VectorXd weights() const;
  void set_weights(const Eigen::VectorXd& w);

  /// y = f(x). Skips zero inputs (one-hot encodings are mostly zeros); no allocation.
  void forward(std::span<const float> x, std::span<float> y) const;
};

/// The logistic function, through portable_exp: the same bits on every machine.
inline double sigmoid(double a) { return 1.0 / (1.0 + portable_exp(-a)); }

}  // namespace irl::mlp
