// Benchmarks of the gesture recogniser on the default bank (tools/make_gesture_bank):
// training (features of the chosen recordings, both GWR layers; nothing saved) with 4
// recordings per class and with all, and recognising one 3 s skeleton recording
// (reading the CSV, the features, both layers, the vote).
//   build/release/bin/gesture_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <fstream>

#include "irl/environment.h"
#include "irl/recognizer.h"
#include "recording_bank.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const fs::path kBank = test::source_path("banks/gestures/manifest.csv");

struct Fixture {
  std::unique_ptr<Environment> env = test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  Bank bank;
  Fixture() {
    std::vector<std::string> classes;
    for (int a = 0; a < env->num_actions(); ++a) classes.emplace_back(env->action_name(a));
    bank = read_bank(kBank, classes);
  }
  std::unique_ptr<Recognizer> make(const std::string& per_class) const {
    return test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                         {"model_dir=", "train_per_class=" + per_class}, env.get());
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void train(benchmark::State& state, const std::string& per_class) {
  if (!fs::exists(kBank)) {
    state.SkipWithError("no default bank: run tools/make_gesture_bank");
    return;
  }
  const Fixture& f = fixture();
  for (auto _ : state) {
    auto r = f.make(per_class);
    r->train(f.bank.recordings);
    benchmark::DoNotOptimize(r.get());
  }
}

void BM_TrainFourPerClass(benchmark::State& state) { train(state, "4"); }
void BM_TrainAllTraining(benchmark::State& state) { train(state, "0"); }

void BM_RecognizeThreeSecondSkeleton(benchmark::State& state) {
  if (!fs::exists(kBank)) {
    state.SkipWithError("no default bank: run tools/make_gesture_bank");
    return;
  }
  const Fixture& f = fixture();
  auto r = f.make("4");
  r->train(f.bank.recordings);
  // The test recording nearest to 3 s (90 frames).
  const Recording* pick = nullptr;
  std::size_t best = 1u << 30;
  for (const auto& rec : f.bank.recordings) {
    if (!rec.test) continue;
    std::ifstream in(rec.file);
    const auto lines = static_cast<std::size_t>(
        std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
    const std::size_t frames = (lines - 1) / 15, d = frames > 90 ? frames - 90 : 90 - frames;
    if (d < best) {
      best = d;
      pick = &rec;
    }
  }
  for (auto _ : state) benchmark::DoNotOptimize(r->recognize(pick->file));
  state.SetLabel(pick->file.filename().string());
}

BENCHMARK(BM_TrainFourPerClass)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TrainAllTraining)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_RecognizeThreeSecondSkeleton)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace irl

BENCHMARK_MAIN();
