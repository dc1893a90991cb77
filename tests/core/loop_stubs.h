// Hand-made loop parts whose every step can be predicted, for the tests of the
// interactive loop: a counter environment (state t at step t, eight actions, reward
// -0.01 until the last, 1 there), a trainer that advises t % 7 and a learner that always chooses 7,
// so every executed action says where it came from.
#pragma once

#include <string>
#include <vector>

#include "feedback/feedback_channel.h"
#include "run/interactive_loop.h"

namespace irl::loop_test {

inline constexpr int kSteps = 20;
inline constexpr int kLearnerAction = 7;

class Counter final : public Environment {
 public:
  int num_states() const override { return kSteps + 1; }
  int num_actions() const override { return 8; }
  int initial_state(Rng&) const override { return 0; }
  std::vector<int> initial_states() const override { return {0}; }
  Outcome step(int s, int) const override {
    return {s + 1, s + 1 == kSteps ? 1.0 : -0.01, s + 1 == kSteps};
  }
  bool is_final(int s) const override { return s == kSteps; }
  int encoding_size() const override { return 1; }
  void encode(int s, std::span<float> out) const override { out[0] = static_cast<float>(s); }
  std::string describe(int s) const override { return std::to_string(s); }
  std::string_view action_name(int) const override { return "a"; }
};

/// Advises state % 7, in the episodes `answers` allows, with `latency`.
class Scripted final : public Trainer {
 public:
  explicit Scripted(int latency = 0, int answer_episodes = 1 << 30)
      : latency_(latency), answer_episodes_(answer_episodes) {}
  int advise(int state, Rng&) override { return episode_ < answer_episodes_ ? state % 7 : kNoAdvice; }
  void begin_episode(int episode) override { episode_ = episode; }
  int latency() const override { return latency_; }

 private:
  int latency_, answer_episodes_, episode_ = 0;
};

/// Chooses `action` (kLearnerAction by default, or the state % 7 with `agree`);
/// keeps every experience, and how many it had seen at each begin_episode().
class Recording final : public Learner {
 public:
  explicit Recording(bool agree = false) : agree_(agree) {}
  int choose(int state, ActionSet, Rng&) override { return agree_ ? state % 7 : kLearnerAction; }
  void begin_episode() override { begun.push_back(seen.size()); }
  void learn(const Experience& e) override { seen.push_back(e); }
  double value(int, int) const override { return 0; }
  std::vector<Experience> seen;
  std::vector<std::size_t> begun;

 private:
  bool agree_;
};

/// The actions an episode executed.
inline std::vector<int> actions(InteractiveLoop& loop) {
  std::vector<StepRecord> steps;
  loop.run_episode(steps);
  std::vector<int> out;
  for (const auto& s : steps) out.push_back(s.action);
  return out;
}

inline LoopParts parts(const Environment& env, Learner& learner, Trainer& trainer,
                const FeedbackChannel& channel, FeedbackType type = FeedbackType::advice,
                double probability = 1) {
  return {.environment = env,
          .learner = learner,
          .trainer = trainer,
          .channel = channel,
          .feedback_probability = probability,
          .theta_min = 0,
          .max_steps = kSteps,
          .type = type};
}

}  // namespace irl::loop_test
