// The perceptron and its Levenberg-Marquardt trainer: the structured J^T J equals
// the one from a finite-difference Jacobian, the Schur solve equals the dense damped
// solve, LM beats plain gradient descent on a known regression, and the saved-network
// file round-trips and refuses damage.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "irl/rng.h"
#include "levenberg_marquardt.h"
#include "network_file.h"
#include "schur_solve.h"
#include "test_support.h"

namespace irl::mlp {
namespace {

Eigen::MatrixXd outputs(const Mlp& net, const Eigen::MatrixXd& x) {
  Eigen::MatrixXd y(x.rows(), net.outputs);
  std::vector<float> in(static_cast<std::size_t>(net.inputs)),
      out(static_cast<std::size_t>(net.outputs));
  for (Eigen::Index n = 0; n < x.rows(); ++n) {
    for (int i = 0; i < net.inputs; ++i)
      in[static_cast<std::size_t>(i)] = static_cast<float>(x(n, i));
    net.forward(in, out);
    for (int k = 0; k < net.outputs; ++k) y(n, k) = out[static_cast<std::size_t>(k)];
  }
  return y;
}

class NormalEquations : public ::testing::TestWithParam<bool> {};

TEST_P(NormalEquations, MatchADenseFiniteDifferenceJacobian) {
  Mlp net = Mlp::random(4, 5, 3, GetParam(), 7);
  // Sparse 0/1 inputs like the affordance encodings, and one dense row.
  Eigen::MatrixXd x(4, 4);
  x << 1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 1, 0.5, -0.25, 0.75, 1;
  Eigen::MatrixXd t = Eigen::MatrixXd::Random(4, 3);
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jte;
  normal_equations(net, x, t, jtj, jte);

  const Eigen::VectorXd w = net.weights();
  const Eigen::Index p = w.size(), residuals = x.rows() * t.cols();
  Eigen::MatrixXd jacobian(residuals, p);
  const double h = 1e-6;
  for (Eigen::Index q = 0; q < p; ++q) {
    Eigen::VectorXd plus = w, minus = w;
    plus(q) += h;
    minus(q) -= h;
    Mlp a = net, b = net;
    a.set_weights(plus);
    b.set_weights(minus);
    // Forward in double precision, as the trainer does.
    Eigen::MatrixXd ya(x.rows(), t.cols()), yb(x.rows(), t.cols());
    for (Eigen::Index n = 0; n < x.rows(); ++n) {
      auto f = [&](const Mlp& m) {
        Eigen::VectorXd hid = (m.w1.leftCols(m.inputs) * x.row(n).transpose() + m.w1.col(m.inputs))
                                  .unaryExpr([](double v) { return sigmoid(v); });
        Eigen::VectorXd hb(m.hidden + 1);
        hb << hid, 1;
        Eigen::VectorXd y = m.w2 * hb;
        if (m.sigmoid_output) y = y.unaryExpr([](double v) { return sigmoid(v); });
        return y;
      };
      ya.row(n) = f(a).transpose();
      yb.row(n) = f(b).transpose();
    }
    const Eigen::MatrixXd d = (ya - yb) / (2 * h);
    jacobian.col(q) = d.reshaped<Eigen::RowMajor>();
  }
  Eigen::MatrixXd y(x.rows(), t.cols());
  {
    Mlp copy = net;
    y = outputs(copy, x);
  }
  const Eigen::VectorXd e = (t - y).reshaped<Eigen::RowMajor>();
  const Eigen::MatrixXd dense = jacobian.transpose() * jacobian;
  EXPECT_LT((dense - jtj).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((jacobian.transpose() * e - jte).cwiseAbs().maxCoeff(), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(OutputActivation, NormalEquations, ::testing::Values(false, true));

class SchurSolve : public ::testing::TestWithParam<bool> {};

TEST_P(SchurSolve, EqualsTheDenseDampedSolveForEveryDamping) {
  Mlp net = Mlp::random(5, 6, 4, GetParam(), 3);
  // Sparse 0/1 rows like the affordance encodings and one dense row; more residuals
  // (30 x 4) than weights (6 x 6 + 4 x 7).
  Eigen::MatrixXd x(30, 5);
  for (int n = 0; n < 30; ++n)
    for (int i = 0; i < 5; ++i) x(n, i) = (n * 7 + i * 3) % 5 < 2 ? 1 : 0;
  x.row(29) << 0.5, -0.25, 0.75, 1, 2;
  Eigen::MatrixXd t(30, 4);
  for (int n = 0; n < 30; ++n)
    for (int k = 0; k < 4; ++k) t(n, k) = std::sin(1.0 + 4 * n + k);
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jte;
  normal_equations(net, x, t, jtj, jte);
  SampleDerivatives sd;
  sample_derivatives(net, x, t, sd);
  NormalBlocks blocks;
  normal_blocks(net, x, sd, blocks);
  EXPECT_EQ(blocks.shared, !GetParam());
  SchurSolver solver;
  solver.prepare(blocks);  // once, for every damping below
  // (At mu 1e-6 the damped matrix's condition number, not the method, limits the
  // agreement of any two solvers to about 1e-9.)
  for (double mu : {1e-4, 1e-2, 1.0, 1e3}) {
    Eigen::MatrixXd damped = jtj;
    damped.diagonal().array() += mu;
    const Eigen::VectorXd dense = damped.ldlt().solve(jte);
    Eigen::VectorXd schur;
    ASSERT_TRUE(solver.solve(mu, schur)) << "mu " << mu;
    ASSERT_EQ(schur.size(), dense.size());
    EXPECT_LT((schur - dense).norm() / dense.norm(), 1e-9) << "mu " << mu;
    EXPECT_LT((damped * schur - jte).norm() / jte.norm(), 1e-9) << "mu " << mu;
  }
}

INSTANTIATE_TEST_SUITE_P(OutputActivation, SchurSolve, ::testing::Values(false, true));

TEST(LevenbergMarquardt, BeatsPlainGradientDescentOnAKnownRegression) {
  // y = sin(x) on [-3, 3]: 1 input, 8 sigmoid hidden units, 1 linear output.
  const int n = 40;
  Eigen::MatrixXd x(n, 1), t(n, 1);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = -3 + 6.0 * i / (n - 1);
    t(i, 0) = std::sin(x(i, 0));
  }
  const int epochs = 50;
  Mlp lm = Mlp::random(1, 8, 1, false, 11);
  const Mlp start = lm;
  const LmResult result = train_levenberg_marquardt(lm, x, t, {epochs, 1e-3, 10, 1e10, true});
  const double lm_error = result.mse.back();
  EXPECT_LT(lm_error, 1e-4);
  for (std::size_t e = 1; e < result.mse.size(); ++e) EXPECT_LE(result.mse[e], result.mse[e - 1]);

  // Plain gradient descent on the same squared error, from the same weights, for the
  // same epochs, with the best of several learning rates.
  double best_gd = 1e9;
  for (double rate : {0.001, 0.003, 0.01, 0.03, 0.1}) {
    Mlp gd = start;
    Eigen::MatrixXd jtj;
    Eigen::VectorXd jte;
    for (int e = 0; e < epochs; ++e) {
      normal_equations(gd, x, t, jtj, jte);  // J^T e is minus half the gradient
      gd.set_weights(gd.weights() + rate * jte);
    }
    const double err = mean_squared_error(gd, x, t);
    if (std::isfinite(err)) best_gd = std::min(best_gd, err);
  }
  EXPECT_GT(best_gd, 1e-3) << "gradient descent reached " << best_gd;
  EXPECT_GT(best_gd, 100 * lm_error);
}

TEST(NetworkFile, RoundTripsExactly) {
  const auto dir = test::temp_dir("net");
  const NetworkFile saved{Mlp::random(20, 30, 13, false, 5), "00112233aabbccdd", 0.0015};
  save_network(dir / "a.net", saved);
  const NetworkFile loaded = load_network(dir / "a.net");
  EXPECT_EQ(loaded.training_hash, saved.training_hash);
  EXPECT_EQ(loaded.net.w1, saved.net.w1);
  EXPECT_EQ(loaded.net.w2, saved.net.w2);
  EXPECT_EQ(loaded.net.hidden, 30);
  EXPECT_FALSE(loaded.net.sigmoid_output);
}

std::string load_error(const std::filesystem::path& path) {
  try {
    load_network(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(NetworkFile, RefusesDamagedFiles) {
  const auto dir = test::temp_dir("damaged");
  save_network(dir / "good.net", {Mlp::random(3, 2, 2, true, 1), "ab", 0.1});
  const std::string text = test::read_file(dir / "good.net");

  std::string flipped = text;
  flipped[flipped.find("w1 ") + 4] ^= 1;
  test::write_file(dir / "flipped.net", flipped);
  EXPECT_NE(load_error(dir / "flipped.net").find("checksum mismatch"), std::string::npos);

  test::write_file(dir / "truncated.net", text.substr(0, text.size() / 2));
  EXPECT_NE(load_error(dir / "truncated.net").find("truncated"), std::string::npos);

  test::write_file(dir / "other.net", "hello\n");
  EXPECT_NE(load_error(dir / "other.net").find("not a saved affordance network"),
            std::string::npos);

  EXPECT_NE(load_error(dir / "missing.net").find("missing.net: cannot read"), std::string::npos);
  test::write_file(dir / "empty.net", "");
  EXPECT_FALSE(load_error(dir / "empty.net").empty());
}

TEST(LevenbergMarquardt, ParallelTrialsGiveTheSameBitsAsOneAfterAnother) {
  // 4 inputs (two one-hot pairs), 6 hidden units, 3 linear outputs: enough refused
  // trials that the second thread's solves are used, and training to convergence so
  // that the stop at mu_max is reached both ways.
  Eigen::MatrixXd x(16, 4), t(16, 3);
  for (int n = 0; n < 16; ++n) {
    x.row(n) << n % 2, 1 - n % 2, (n / 2) % 2, 1 - (n / 2) % 2;
    for (int k = 0; k < 3; ++k) t(n, k) = std::cos(0.7 * n + 2.0 * k);
  }
  for (const int epochs : {5, 200}) {
    Mlp one = Mlp::random(4, 6, 3, false, 5);
    Mlp two = one;
    const LmResult a = train_levenberg_marquardt(one, x, t, {epochs, 1e-3, 10, 1e10, false});
    const LmResult b = train_levenberg_marquardt(two, x, t, {epochs, 1e-3, 10, 1e10, true});
    EXPECT_EQ(a.mse, b.mse) << epochs;
    EXPECT_EQ(a.trials, b.trials) << epochs;
    EXPECT_EQ(a.mu, b.mu) << epochs;
    EXPECT_EQ(a.unused_trials, 0);
    EXPECT_TRUE(one.weights() == two.weights()) << epochs;  // bit for bit
    if (epochs == 200) {
      // Every path was taken: the stop at mu_max (7 epochs here), refused trials whose
      // successor came from the second thread, and second-thread solves left unused.
      EXPECT_LT(a.mse.size(), 200u);
      EXPECT_GT(a.trials, static_cast<int>(a.mse.size()) - 1);
      EXPECT_GT(b.unused_trials, 0);
    }
  }
}

}  // namespace
}  // namespace irl::mlp
