#include "interactive_loop.h"

namespace irl {

InteractiveLoop::InteractiveLoop(const LoopParts& parts, std::uint64_t seed,
                                 std::uint64_t availability_seed)
    : parts_(parts),
      all_actions_(ActionSet::first(parts.environment.num_actions())),
      rng_(seed),
      availability_(availability_seed) {}

int InteractiveLoop::bypass(int state, int candidate, EpisodeRecord& record) {
  ActionSet remaining = all_actions_;
  while (parts_.affordance->predicts_failure(state, candidate)) {
    remaining.remove(candidate);
    if (remaining.empty()) break;
    ++record.bypasses;
    candidate = parts_.learner.choose(state, remaining, rng_);
  }
  return candidate;
}

int InteractiveLoop::decide(int state, EpisodeRecord& record) {
  int candidate = -1;
  if (parts_.feedback_probability > 0 && rng_.bernoulli(parts_.feedback_probability)) {
    ++record.advice_offered;
    const int advised = parts_.trainer.advise(state, rng_);
    const Prediction p = parts_.channel.deliver(advised, rng_);
    if (p.confidence > parts_.theta_min) {
      ++record.advice_accepted;
      record.advice_correct += p.label == advised ? 1 : 0;
      candidate = p.label;
    }
  } else if (parts_.volunteered_advice) {
    Prediction p;
    if (parts_.channel.volunteered(p)) {
      // Correct or not is judged against what the trainer would have advised.
      ++record.advice_offered;
      const int advised = parts_.trainer.advise(state, rng_);
      if (p.confidence > parts_.theta_min) {
        ++record.advice_accepted;
        record.advice_correct += p.label == advised ? 1 : 0;
        candidate = p.label;
      }
    }
  }
  if (candidate < 0) candidate = parts_.learner.choose(state, all_actions_, rng_);
  if (parts_.affordance != nullptr && parts_.eta > 0 && availability_.bernoulli(parts_.eta))
    candidate = bypass(state, candidate, record);
  return candidate;
}

namespace {

/// What one decision did, from the counters before and after it.
StepRecord step_record(const EpisodeRecord& before, const EpisodeRecord& after, int state,
                       int action, const Outcome& o) {
  return {state,
          action,
          o.next,
          o.reward,
          o.terminal,
          after.advice_offered > before.advice_offered,
          after.advice_accepted > before.advice_accepted,
          after.bypasses - before.bypasses};
}

/// Records every executed step of an episode (irl replay).
class TrajectoryRecorder final : public StepObserver {
 public:
  explicit TrajectoryRecorder(std::vector<StepRecord>& steps) : steps_(steps) {}
  void before_step(const StepRecord&) override {}
  void after_step(const StepRecord& step) override { steps_.push_back(step); }

 private:
  std::vector<StepRecord>& steps_;
};

}  // namespace

template <bool kObserve>
EpisodeRecord InteractiveLoop::run(StepObserver* observer) {
  EpisodeRecord record;
  // The counters before the decision of the action executed next, so that a
  // recorded step tells what its decision did without a hook inside decide().
  [[maybe_unused]] EpisodeRecord before;
  const Environment& env = parts_.environment;
  int state = env.initial_state(rng_);
  int action = decide(state, record);
  for (int t = 0; t < parts_.max_steps; ++t) {
    if constexpr (kObserve) observer->before_step(step_record(before, record, state, action, {}));
    const Outcome o = env.step(state, action);
    record.ret += o.reward;
    ++record.steps;
    if constexpr (kObserve) observer->after_step(step_record(before, record, state, action, o));
    if (o.terminal) {
      parts_.learner.learn({state, action, o.reward, 0, 0, true});
      record.failure = o.failed();
      record.success = !o.failed();
      break;
    }
    // On a truncated episode's last step the next action is still chosen, so that
    // SARSA bootstraps on it as on every other step; as it is never executed, its
    // advice and bypasses are not counted.
    EpisodeRecord unexecuted;
    if constexpr (kObserve) before = record;
    const int next_action = decide(o.next, t + 1 < parts_.max_steps ? record : unexecuted);

    parts_.learner.learn({state, action, o.reward, o.next, next_action, false});
    state = o.next;
    action = next_action;
  }
  return record;
}

EpisodeRecord InteractiveLoop::run_episode() { return run<false>(nullptr); }

EpisodeRecord InteractiveLoop::run_episode(std::vector<StepRecord>& trajectory) {
  trajectory.clear();
  TrajectoryRecorder recorder(trajectory);
  return run<true>(&recorder);
}

EpisodeRecord InteractiveLoop::run_episode(StepObserver& observer) { return run<true>(&observer); }

}  // namespace irl
