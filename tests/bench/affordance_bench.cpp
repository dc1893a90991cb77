// Benchmarks of the affordance network's Levenberg-Marquardt training on the cleaning
// table's 371 (state, action) pairs (20 inputs, 30 hidden units, 13 outputs, 1,033
// weights): 100 epochs end to end (wall time; /1 with parallel trials, the default, /0
// one trial after another), and each phase of one epoch on its own: the
// Jacobian (forward passes and per-sample derivatives), J^T J, the damped solve (the
// dense Cholesky of all 1,033 weights, and the Schur solve over the 630 hidden-layer
// weights), and the trial error.
//   build/release/bin/affordance_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include "irl/affordance.h"
#include "irl/environment.h"
#include "levenberg_marquardt.h"
#include "schur_solve.h"
#include "fixed_order.h"
#include "test_support.h"

namespace irl {
namespace {

struct Fixture {
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  Eigen::MatrixXd x, t;
  mlp::Mlp start;
  mlp::Mlp trained;  ///< after 20 epochs: a typical mid-training point
  Fixture() {
    const auto pairs = affordance_pairs(*env, 0, 1);
    const int in = env->encoding_size() + env->num_actions(), out = env->encoding_size();
    x.resize(static_cast<Eigen::Index>(pairs.size()), in);
    t.resize(static_cast<Eigen::Index>(pairs.size()), out);
    std::vector<float> a(static_cast<std::size_t>(in)), b(static_cast<std::size_t>(out));
    for (std::size_t n = 0; n < pairs.size(); ++n) {
      affordance_input(*env, pairs[n].state, pairs[n].action, a);
      affordance_target(*env, pairs[n].state, pairs[n].action, b);
      for (int i = 0; i < in; ++i) x(static_cast<Eigen::Index>(n), i) = a[static_cast<std::size_t>(i)];
      for (int k = 0; k < out; ++k) t(static_cast<Eigen::Index>(n), k) = b[static_cast<std::size_t>(k)];
    }
    start = mlp::Mlp::random(in, 30, out, false, 2018);
    trained = start;
    mlp::train_levenberg_marquardt(trained, x, t, {20, 1e-3, 10, 1e10, true});
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

/// Argument 1: parallel trials (the default), 0: one trial after another.
void BM_Train100Epochs(benchmark::State& state) {
  const Fixture& f = fixture();
  mlp::LmResult r;
  for (auto _ : state) {
    mlp::Mlp net = f.start;
    r = mlp::train_levenberg_marquardt(net, f.x, f.t, {100, 1e-3, 10, 1e10, state.range(0) != 0});
    benchmark::DoNotOptimize(net.w1.data());
  }
  const double epochs = static_cast<double>(r.mse.size() - 1);
  state.counters["trials_per_epoch"] = static_cast<double>(r.trials) / epochs;
  state.counters["unused_trials"] = r.unused_trials;
  state.counters["jacobian_ms"] = 1e3 * r.seconds.jacobian;
  state.counters["jtj_ms"] = 1e3 * r.seconds.normal;
  state.counters["solve_ms"] = 1e3 * r.seconds.solve;
  state.counters["error_ms"] = 1e3 * r.seconds.error;
  state.counters["final_mse"] = r.mse.back();
}

void BM_Jacobian(benchmark::State& state) {
  const Fixture& f = fixture();
  mlp::SampleDerivatives d;
  for (auto _ : state) {
    mlp::sample_derivatives(f.trained, f.x, f.t, d);
    benchmark::DoNotOptimize(d.h.data());
  }
}

void BM_NormalBlocks(benchmark::State& state) {
  const Fixture& f = fixture();
  mlp::SampleDerivatives d;
  mlp::sample_derivatives(f.trained, f.x, f.t, d);
  mlp::NormalBlocks b;
  for (auto _ : state) {
    mlp::normal_blocks(f.trained, f.x, d, b);
    benchmark::DoNotOptimize(b.b.data());
  }
}

void BM_FullNormalEquations(benchmark::State& state) {
  const Fixture& f = fixture();
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jte;
  for (auto _ : state) {
    mlp::normal_equations(f.trained, f.x, f.t, jtj, jte);
    benchmark::DoNotOptimize(jtj.data());
  }
}

/// The solve before the Schur elimination: Cholesky of all of J^T J + mu I.
void BM_DenseDampedSolve(benchmark::State& state) {
  const Fixture& f = fixture();
  Eigen::MatrixXd jtj, damped;
  Eigen::VectorXd jte;
  mlp::normal_equations(f.trained, f.x, f.t, jtj, jte);
  for (auto _ : state) {
    damped = jtj;
    damped.diagonal().array() += 1e-3;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(damped);
    Eigen::VectorXd dw = llt.solve(jte);
    benchmark::DoNotOptimize(dw.data());
  }
}

/// J^T J in blocks at the mid-training weights.
mlp::NormalBlocks blocks() {
  const Fixture& f = fixture();
  mlp::SampleDerivatives d;
  mlp::sample_derivatives(f.trained, f.x, f.t, d);
  mlp::NormalBlocks b;
  mlp::normal_blocks(f.trained, f.x, d, b);
  return b;
}

/// Once per epoch: the output blocks' eigen-decompositions and the projected coupling.
void BM_SchurPrepare(benchmark::State& state) {
  const mlp::NormalBlocks b = blocks();
  mlp::SchurSolver solver;
  for (auto _ : state) {
    solver.prepare(b);
    benchmark::ClobberMemory();
  }
}

/// Once per damping tried: the Schur complement, its Cholesky, back-substitution.
void BM_SchurSolve(benchmark::State& state) {
  const mlp::NormalBlocks b = blocks();
  mlp::SchurSolver solver;
  solver.prepare(b);
  Eigen::VectorXd dw;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(1e-3, dw));
    benchmark::DoNotOptimize(dw.data());
  }
}

/// The 630 x 630 factorisation alone, on the damped J^T J's hidden-layer block: Eigen's
/// LLT (/0), fixed_order.h's baseline path (/1) and its AVX2 path (/2, where the CPU has it).
void BM_Cholesky630(benchmark::State& state) {
  const Fixture& f = fixture();
  Eigen::MatrixXd jtj, a;
  Eigen::VectorXd jte;
  mlp::normal_equations(f.trained, f.x, f.t, jtj, jte);
  const Eigen::MatrixXd s = jtj.topLeftCorner(630, 630) + 1e-3 * Eigen::MatrixXd::Identity(630, 630);
  const auto path = state.range(0);
  if (path == 2 && mlp::resolved_isa() != mlp::Isa::avx2) {
    state.SkipWithError("no AVX2 on this CPU");
    return;
  }
  for (auto _ : state) {
    a = s;
    if (path == 0) {
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(a);
      benchmark::DoNotOptimize(llt.info());
    } else {
      benchmark::DoNotOptimize(mlp::cholesky_lower(a.data(), 630, 630,
                                                   path == 1 ? mlp::Isa::baseline : mlp::Isa::avx2));
    }
    benchmark::DoNotOptimize(a.data());
  }
  state.counters["GFLOPs"] = benchmark::Counter(630.0 * 630 * 630 / 3, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_MeanSquaredError(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(mlp::mean_squared_error(f.trained, f.x, f.t));
}

BENCHMARK(BM_Train100Epochs)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Jacobian)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NormalBlocks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullNormalEquations)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseDampedSolve)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SchurPrepare)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SchurSolve)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cholesky630)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeanSquaredError)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace irl

BENCHMARK_MAIN();
