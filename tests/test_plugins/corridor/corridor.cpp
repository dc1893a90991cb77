// An environment the tests use and nothing else: a corridor of five cells, the agent
// starting in the first and the goal in the last, moves left and right, -1 a step. It
// has no view (irl/view.h), so that the commands that draw can be seen refusing one.
#include <algorithm>
#include <string>

#include "irl/environment.h"

namespace {

constexpr int kCells = 5;

class Corridor final : public irl::Environment {
 public:
  int num_states() const override { return kCells; }
  int num_actions() const override { return 2; }
  int initial_state(irl::Rng&) const override { return 0; }
  std::vector<int> initial_states() const override { return {0}; }
  irl::Outcome step(int s, int a) const override {
    const int next = std::clamp(s + (a == 0 ? -1 : 1), 0, kCells - 1);
    return {next, -1.0, next == kCells - 1};
  }
  bool is_final(int s) const override { return s == kCells - 1; }
  int encoding_size() const override { return kCells; }
  void encode(int s, std::span<float> out) const override {
    std::fill(out.begin(), out.begin() + kCells, 0.0f);
    out[static_cast<std::size_t>(s)] = 1;
  }
  std::string describe(int s) const override { return "cell " + std::to_string(s); }
  std::string_view action_name(int a) const override { return a == 0 ? "left" : "right"; }
};

const irl::Descriptor& describe_plugin() {
  static const irl::Descriptor d{
      .kind = irl::Kind::environment,
      .name = "corridor",
      .version = "1.0.0",
      .doc = "a corridor of five cells without a view (tests only)",
      .params = {},
      .create = [](const irl::CreateArgs&) -> std::unique_ptr<irl::Plugin> {
        return std::make_unique<Corridor>();
      }};
  return d;
}

}  // namespace

IRL_PLUGIN(describe_plugin)
