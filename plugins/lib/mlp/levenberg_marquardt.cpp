#include "levenberg_marquardt.h"

#include <algorithm>
#include <ctime>
#include <future>
#include <iterator>

#include "fixed_order.h"
#include "schur_solve.h"

namespace irl::mlp {

namespace {

/// The forward pass of one sample: hidden outputs (bias 1 appended) and outputs.
void forward(const Mlp& net, const Eigen::Ref<const Eigen::VectorXd>& x,
             Eigen::Ref<Eigen::VectorXd> h, Eigen::Ref<Eigen::VectorXd> y) {
  h.head(net.hidden) =
      (net.w1.leftCols(net.inputs) * x + net.w1.col(net.inputs)).unaryExpr([](double v) {
        return sigmoid(v);
      });
  h(net.hidden) = 1;
  y.noalias() = net.w2 * h;
  if (net.sigmoid_output) y = y.unaryExpr([](double v) { return sigmoid(v); });
}

/// The calling thread's CPU time: phases timed by it do not grow when other processes
/// share the cores.
struct Clock {
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};
double since(double t0) { return Clock::now() - t0; }

}  // namespace

double mean_squared_error(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t) {
  Eigen::VectorXd h(net.hidden + 1), y(net.outputs);
  double sse = 0;
  for (Eigen::Index n = 0; n < x.rows(); ++n) {
    forward(net, x.row(n).transpose(), h, y);
    sse += (t.row(n).transpose() - y).squaredNorm();
  }
  return sse / static_cast<double>(x.rows() * t.cols());
}

void sample_derivatives(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                        SampleDerivatives& out) {
  const Eigen::Index samples = x.rows();
  out.h.resize(net.hidden + 1, samples);
  out.s.resize(net.hidden, samples);
  out.d.resize(net.outputs, samples);
  out.e.resize(net.outputs, samples);
  for (Eigen::Index n = 0; n < samples; ++n) {
    forward(net, x.row(n).transpose(), out.h.col(n), out.e.col(n));
    const auto h = out.h.col(n).head(net.hidden).array();
    out.s.col(n) = h * (1 - h);
    const auto y = out.e.col(n).array();
    if (net.sigmoid_output)
      out.d.col(n) = y * (1 - y);
    else
      out.d.col(n).setOnes();
    out.e.col(n) = t.row(n).transpose() - out.e.col(n);
  }
}

void normal_blocks(const Mlp& net, const Eigen::MatrixXd& x, const SampleDerivatives& sd,
                   NormalBlocks& out, int threads, double* helper_seconds) {
  // Weight (j, i) of W1 is parameter i * hidden + j: the W1 x W1 block for inputs
  // (i, i') is then one contiguous hidden x hidden block of B. Every piece is a
  // product over the samples where the inputs involved are not zero (one-hot codes
  // are mostly zeros), gathered so that the products run on contiguous columns.
  const int hidden = net.hidden, hb = net.hidden + 1, outputs = net.outputs;
  const int inputs = net.inputs + 1, p1 = hidden * inputs;  // the bias input last
  const Eigen::Index samples = x.rows();
  out.hidden = hidden;
  out.outputs = outputs;
  out.shared = !net.sigmoid_output;
  const int blocks = out.shared ? 1 : outputs;
  const Eigen::MatrixXd w2 = net.w2.leftCols(hidden);
  auto input = [&](Eigen::Index n, int i) { return i < net.inputs ? x(n, i) : 1.0; };
  std::vector<std::vector<Eigen::Index>> nonzero(static_cast<std::size_t>(inputs));
  for (int i = 0; i < inputs; ++i)
    for (Eigen::Index n = 0; n < samples; ++n)
      if (input(n, i) != 0) nonzero[static_cast<std::size_t>(i)].push_back(n);

  // J^T e: input i's block of g1 is sum_n x_ni s_n o (W^T (d_n o e_n)); g2_k = H (d_k o e_k).
  const Eigen::MatrixXd de = sd.d.cwiseProduct(sd.e);
  const Eigen::MatrixXd ue = sd.s.cwiseProduct(w2.transpose() * de);
  out.g.resize(net.num_weights());
  for (int i = 0; i < inputs; ++i)
    out.g.segment(i * hidden, hidden) =
        i < net.inputs ? Eigen::VectorXd(ue * x.col(i)) : Eigen::VectorXd(ue.rowwise().sum());
  const Eigen::MatrixXd g2 = sd.h * de.transpose();
  for (int k = 0; k < outputs; ++k) out.g.segment(p1 + k * hb, hb) = g2.col(k);

  // A_k = H diag(d_k^2) H^T; E_k(:, block i) = sum_n x_ni d_nk^2 h_n s_n^T.
  const Eigen::MatrixXd d2 = sd.d.cwiseAbs2();
  out.a.resize(static_cast<std::size_t>(blocks));
  std::vector<Eigen::MatrixXd> e(static_cast<std::size_t>(blocks), Eigen::MatrixXd(hb, p1));
  for (int k = 0; k < blocks; ++k)
    out.a[static_cast<std::size_t>(k)].noalias() = sd.h * d2.row(k).asDiagonal() * sd.h.transpose();
  // Linear outputs: each block of E is hs ss^T by fixed_order.h.
  Eigen::MatrixXd hs, ss;
  for (int i = 0; i < inputs; ++i) {
    const auto& rows = nonzero[static_cast<std::size_t>(i)];
    const auto m = static_cast<Eigen::Index>(rows.size());
    hs.resize(hb, m);
    ss.resize(hidden, m);
    for (Eigen::Index c = 0; c < m; ++c) {
      hs.col(c) = input(rows[static_cast<std::size_t>(c)], i) * sd.h.col(rows[static_cast<std::size_t>(c)]);
      ss.col(c) = sd.s.col(rows[static_cast<std::size_t>(c)]);
    }
    for (int k = 0; k < blocks; ++k) {
      auto block = e[static_cast<std::size_t>(k)].middleCols(i * hidden, hidden);
      if (out.shared) {
        multiply_transposed(hs.data(), hb, ss.data(), hidden, hb, hidden, static_cast<int>(m),
                            block.data(), hb);
      } else {
        Eigen::VectorXd w(m);
        for (Eigen::Index c = 0; c < m; ++c) w(c) = d2(k, rows[static_cast<std::size_t>(c)]);
        block.noalias() = hs * w.asDiagonal() * ss.transpose();
      }
    }
  }

  // B, lower triangle of blocks: block (r, c) = sum_n x_nr x_nc U_n^T U_n with
  // U_n = diag(d_n) W diag(s_n). Linear outputs: U_n^T U_n = (W^T W) o (s_n s_n^T).
  out.b.setZero(p1, p1);
  if (out.shared) {
    const Eigen::MatrixXd omega = w2.transpose() * w2;
    // The blocks (r, c) with samples in common, split in two halves of about equal work
    // for two threads; each block is one thread's alone, so the bits do not depend on it.
    struct Pair {
      int r, c;
      std::vector<Eigen::Index> both;
    };
    std::vector<Pair> pairs;
    std::size_t work = 0;
    for (int c = 0; c < inputs; ++c)
      for (int r = c; r < inputs; ++r) {
        const auto& rr = nonzero[static_cast<std::size_t>(r)];
        const auto& cc = nonzero[static_cast<std::size_t>(c)];
        Pair pair{r, c, {}};
        std::set_intersection(rr.begin(), rr.end(), cc.begin(), cc.end(),
                              std::back_inserter(pair.both));
        if (pair.both.empty()) continue;
        work += pair.both.size();
        pairs.push_back(std::move(pair));
      }
    // Each block is (left right^T) o omega, the product by fixed_order.h (the same bits
    // with or without AVX2).
    auto assemble = [&](std::size_t from, std::size_t to) {
      const double t0 = Clock::now();
      Eigen::MatrixXd left, right, product(hidden, hidden);
      for (std::size_t p = from; p < to; ++p) {
        const auto& [r, c, both] = pairs[p];
        const auto m = static_cast<Eigen::Index>(both.size());
        left.resize(hidden, m);
        right.resize(hidden, m);
        for (Eigen::Index q = 0; q < m; ++q) {
          const Eigen::Index n = both[static_cast<std::size_t>(q)];
          right.col(q) = sd.s.col(n);
          left.col(q) = (input(n, r) * input(n, c)) * sd.s.col(n);
        }
        multiply_transposed(left.data(), hidden, right.data(), hidden, hidden, hidden,
                            static_cast<int>(m), product.data(), hidden);
        out.b.block(r * hidden, c * hidden, hidden, hidden) = product.cwiseProduct(omega);
      }
      return since(t0);
    };
    std::size_t half = 0;
    if (threads > 1)
      for (std::size_t sum = 0; half < pairs.size() && 2 * sum < work; ++half)
        sum += pairs[half].both.size();
    if (half > 0) {
      auto second = std::async(std::launch::async, assemble, half, pairs.size());
      assemble(0, half);
      const double helper = second.get();
      if (helper_seconds != nullptr) *helper_seconds += helper;
    } else {
      assemble(0, pairs.size());
    }
  } else {
    Eigen::MatrixXd u(outputs, hidden), m(hidden, hidden);
    std::vector<int> nz;
    for (Eigen::Index n = 0; n < samples; ++n) {
      nz.clear();
      for (int i = 0; i < inputs; ++i)
        if (input(n, i) != 0) nz.push_back(i);
      u.noalias() = sd.d.col(n).asDiagonal() * w2 * sd.s.col(n).asDiagonal();
      m.noalias() = u.transpose() * u;
      for (std::size_t c = 0; c < nz.size(); ++c)
        for (std::size_t r = c; r < nz.size(); ++r)
          out.b.block(nz[r] * hidden, nz[c] * hidden, hidden, hidden) +=
              (input(n, nz[r]) * input(n, nz[c])) * m;
    }
  }

  if (out.shared) {  // C_k = E diag(1 kron W2(k, :)), never formed (coupling() does)
    out.c.clear();
    out.e = std::move(e[0]);
    out.w2 = w2;
    return;
  }
  out.c.resize(static_cast<std::size_t>(outputs));
  for (int k = 0; k < outputs; ++k) {
    const Eigen::MatrixXd& ek = e[static_cast<std::size_t>(k)];
    auto& ck = out.c[static_cast<std::size_t>(k)];
    ck.resize(hb, p1);
    for (int i = 0; i < inputs; ++i)
      ck.middleCols(i * hidden, hidden) =
          ek.middleCols(i * hidden, hidden) * w2.row(k).asDiagonal();
  }
}

Eigen::MatrixXd coupling(const NormalBlocks& nb, int k) {
  if (!nb.shared) return nb.c[static_cast<std::size_t>(k)];
  Eigen::MatrixXd ck(nb.e.rows(), nb.e.cols());
  const Eigen::Index inputs = nb.e.cols() / nb.hidden;
  for (Eigen::Index i = 0; i < inputs; ++i)
    ck.middleCols(i * nb.hidden, nb.hidden) =
        nb.e.middleCols(i * nb.hidden, nb.hidden) * nb.w2.row(k).asDiagonal();
  return ck;
}

void normal_equations(const Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                      Eigen::MatrixXd& jtj, Eigen::VectorXd& jte) {
  SampleDerivatives sd;
  sample_derivatives(net, x, t, sd);
  NormalBlocks nb;
  normal_blocks(net, x, sd, nb);
  const int hb = net.hidden + 1, p1 = static_cast<int>(nb.b.rows()), p = net.num_weights();
  jtj.setZero(p, p);
  jtj.topLeftCorner(p1, p1) = nb.b.selfadjointView<Eigen::Lower>();
  for (int k = 0; k < net.outputs; ++k) {
    const int row0 = p1 + k * hb;
    jtj.block(row0, row0, hb, hb) = nb.a[static_cast<std::size_t>(nb.shared ? 0 : k)];
    const Eigen::MatrixXd ck = coupling(nb, k);
    jtj.block(row0, 0, hb, p1) = ck;
    jtj.block(0, row0, p1, hb) = ck.transpose();
  }
  jte = nb.g;
}

namespace {

/// One damped trial: the step for `mu` and, if the damped matrix was positive definite,
/// the error after it, with the CPU time of the thread that ran it.
struct Trial {
  double mu = 0;
  bool solved = false;
  double mse = 0;
  Eigen::VectorXd dw;
  double solve_seconds = 0, error_seconds = 0;
  SchurWork work;
  Mlp net;  ///< the trial's weights

  void run(const SchurSolver& solver, const Eigen::VectorXd& w, const Eigen::MatrixXd& x,
           const Eigen::MatrixXd& t) {
    auto t0 = Clock::now();
    solved = solver.solve(mu, dw, work);
    solve_seconds = since(t0);
    error_seconds = 0;
    if (!solved) return;
    t0 = Clock::now();
    net.set_weights(w + dw);
    mse = mean_squared_error(net, x, t);
    error_seconds = since(t0);
  }
};

}  // namespace

LmResult train_levenberg_marquardt(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& t,
                                   const LmSettings& settings) {
  LmResult result;
  double mse = mean_squared_error(net, x, t);
  result.mse.push_back(mse);
  double mu = settings.mu;
  SampleDerivatives sd;
  NormalBlocks blocks;
  SchurSolver solver;
  Trial trials[2];
  trials[0].net = trials[1].net = net;
  auto account = [&result](const Trial& trial) {
    result.seconds.solve += trial.solve_seconds;
    result.seconds.error += trial.error_seconds;
  };
  bool converged = false;
  for (int epoch = 0; epoch < settings.epochs && !converged; ++epoch) {
    auto t0 = Clock::now();
    sample_derivatives(net, x, t, sd);
    result.seconds.jacobian += since(t0);
    t0 = Clock::now();
    normal_blocks(net, x, sd, blocks, settings.parallel_trials ? 2 : 1, &result.seconds.normal);
    result.seconds.normal += since(t0);
    t0 = Clock::now();
    solver.prepare(blocks);  // what every damping of this epoch shares
    result.seconds.solve += since(t0);
    const Eigen::VectorXd w = net.weights();
    bool next_ready = false;  // trials[1] holds the damping after trials[0]'s, solved
    while (true) {
      const Trial* trial = &trials[0];
      if (next_ready) {
        trial = &trials[1];
        next_ready = false;
      } else if (settings.parallel_trials && mu * settings.mu_factor <= settings.mu_max) {
        // The damping a refusal leads to, on a second thread; decisions stay those of
        // one trial after another, so the weights are the same bits.
        trials[0].mu = mu;
        trials[1].mu = mu * settings.mu_factor;
        auto next = std::async(std::launch::async, [&] { trials[1].run(solver, w, x, t); });
        trials[0].run(solver, w, x, t);
        next.get();
        account(trials[1]);
        next_ready = true;
      } else {
        trials[0].mu = mu;
        trials[0].run(solver, w, x, t);
      }
      if (trial == &trials[0]) account(trials[0]);
      ++result.trials;
      if (trial->solved && trial->mse < mse) {
        mse = trial->mse;
        net.set_weights(w + trial->dw);
        mu = std::max(mu / settings.mu_factor, 1e-300);
        if (next_ready) ++result.unused_trials;
        break;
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
