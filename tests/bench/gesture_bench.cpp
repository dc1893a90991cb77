// Benchmarks of the gesture recogniser on the default bank (tools/make_gesture_bank):
// training (features of the chosen recordings, both GWR layers; nothing saved) with 4
// recordings per class and with all, recognising one 3 s skeleton recording (reading
// the CSV, the features, both layers, the vote), and the depth trackers.
//   build/release/bin/gesture_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <fstream>

#include "irl/environment.h"
#include "irl/recognizer.h"
#include "depth_renderer.h"
#include "depth_skeleton.h"
#include "hand_tracker.h"
#include "feedback/recording_bank.h"
#include "skeleton.h"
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

// The live depth camera's cost per frame: one 320x240 depth frame through the streaming
// tracker to skeleton joints (gesture::DepthSkeletonTracker), the frames rendered from
// the default bank's test recording nearest to 3 s, cycled; beside it, the recording's
// tracker (track_hand) over the whole recording.
const gesture::DepthRecording& depth_recording() {
  static const gesture::DepthRecording r = [] {
    const Fixture& f = fixture();
    const Recording* pick = nullptr;
    for (const auto& rec : f.bank.recordings)
      if (rec.test && (!pick || rec.file.filename() < pick->file.filename())) pick = &rec;
    return gesture::synth::render_depth_recording(gesture::read_skeleton_csv(pick->file));
  }();
  return r;
}
void BM_DepthSkeletonFrame(benchmark::State& state) {
  if (!fs::exists(kBank)) {
    state.SkipWithError("no default bank: run tools/make_gesture_bank");
    return;
  }
  const gesture::DepthRecording& r = depth_recording();
  gesture::DepthSkeletonTracker tracker(r.intrinsics);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.add(r.frames[i]));
    i = (i + 1) % r.frames.size();
  }
}
void BM_TrackHandRecording(benchmark::State& state) {
  if (!fs::exists(kBank)) {
    state.SkipWithError("no default bank: run tools/make_gesture_bank");
    return;
  }
  const gesture::DepthRecording& r = depth_recording();
  for (auto _ : state) benchmark::DoNotOptimize(gesture::track_hand(r));
  state.SetLabel(std::to_string(r.frames.size()) + " frames");
}

BENCHMARK(BM_TrainFourPerClass)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TrainAllTraining)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_RecognizeThreeSecondSkeleton)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthSkeletonFrame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrackHandRecording)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace irl

BENCHMARK_MAIN();
