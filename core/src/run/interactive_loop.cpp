#include "run/interactive_loop.h"

namespace irl {

InteractiveLoop::InteractiveLoop(const LoopParts& parts, std::uint64_t seed,
                                 std::uint64_t availability_seed)
    : parts_(parts),
      all_actions_(ActionSet::first(parts.environment.num_actions())),
      rng_(seed),
      availability_(availability_seed),
      latency_(parts.trainer.latency()),
      pending_(static_cast<std::size_t>(latency_) + 1) {
  if (parts.type == FeedbackType::persistent)
    remembered_.assign(static_cast<std::size_t>(parts.environment.num_states()), -1);
}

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

InteractiveLoop::Pending InteractiveLoop::trainer_advice(int state, int action, int decision) {
  Pending asked{kNoAdvice, action};
  if (parts_.feedback_probability > 0 && rng_.bernoulli(parts_.feedback_probability))
    asked.advised = parts_.trainer.advise(state, rng_);
  if (latency_ == 0) return asked;
  // A ring of latency + 1: the slot written now is read latency decisions later, and
  // the slot read now was written latency decisions ago (empty early in an episode).
  const auto slots = static_cast<int>(pending_.size());
  pending_[static_cast<std::size_t>(decision % slots)] = asked;
  return pending_[static_cast<std::size_t>((decision + 1) % slots)];
}

int InteractiveLoop::recall(int state) {
  const int rule = remembered_[static_cast<std::size_t>(state)];
  if (rule < 0) return -1;
  const double keep = parts_.retention;
  return keep >= 1 || (keep > 0 && rng_.bernoulli(keep)) ? rule : -1;
}

int InteractiveLoop::accept(const Prediction& p, int advised, EpisodeRecord& record) const {
  ++record.advice_offered;
  if (p.confidence <= parts_.theta_min) return -1;
  ++record.advice_accepted;
  record.advice_correct += p.label == advised ? 1 : 0;
  return p.label;
}

template <FeedbackType kType>
int InteractiveLoop::decide(int state, int decision, EpisodeRecord& record) {
  int candidate = -1;
  if constexpr (kType != FeedbackType::evaluation) {
    const int advised = trainer_advice(state, 0, decision).advised;
    if (advised != kNoAdvice) {
      candidate = accept(parts_.channel.deliver(advised, rng_), advised, record);
      if constexpr (kType == FeedbackType::persistent)
        if (candidate >= 0) remembered_[static_cast<std::size_t>(state)] = candidate;
    } else if (parts_.volunteered_advice) {
      Prediction p;
      // Correct or not is judged against what the trainer would have advised.
      if (parts_.channel.volunteered(p))
        candidate = accept(p, parts_.trainer.advise(state, rng_), record);
    }
    if constexpr (kType == FeedbackType::persistent)
      if (candidate < 0) candidate = recall(state);
  }
  if (candidate < 0) candidate = parts_.learner.choose(state, all_actions_, rng_);
  if (parts_.affordance != nullptr && parts_.eta > 0 && availability_.bernoulli(parts_.eta))
    candidate = bypass(state, candidate, record);
  return candidate;
}

double InteractiveLoop::evaluation(int state, int action, int t, EpisodeRecord& record) {
  const Pending rating = trainer_advice(state, action, t);
  if (rating.advised == kNoAdvice) return 0;
  // The trainer's (possibly mistaken) best action goes through the channel; the
  // action rated is good when it is the one understood.
  const int understood =
      accept(parts_.channel.deliver(rating.advised, rng_), rating.advised, record);
  if (understood < 0) return 0;
  return parts_.evaluation_weight * (understood == rating.action ? 1.0 : -1.0);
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

template <bool kObserve, FeedbackType kType>
EpisodeRecord InteractiveLoop::run(StepObserver* observer) {
  EpisodeRecord record;
  // The counters before the decision of the action executed next, so that a
  // recorded step tells what its decision did without a hook inside decide().
  [[maybe_unused]] EpisodeRecord before;
  const Environment& env = parts_.environment;
  parts_.trainer.begin_episode(episode_++);
  parts_.learner.begin_episode();
  if (latency_ > 0) std::fill(pending_.begin(), pending_.end(), Pending{});
  int state = env.initial_state(rng_);
  int action = decide<kType>(state, 0, record);
  for (int t = 0; t < parts_.max_steps; ++t) {
    if constexpr (kObserve) observer->before_step(step_record(before, record, state, action, {}));
    const Outcome o = env.step(state, action);
    record.ret += o.reward;
    ++record.steps;
    // The return is the environment's; only the learner sees the shaped reward.
    double reward = o.reward;
    if constexpr (kType == FeedbackType::evaluation) reward += evaluation(state, action, t, record);
    if constexpr (kObserve) observer->after_step(step_record(before, record, state, action, o));
    if (o.terminal) {
      parts_.learner.learn({state, action, reward, 0, 0, true});
      record.failure = o.failed();
      record.success = !o.failed();
      break;
    }
    // On a truncated episode's last step the next action is still chosen, so that
    // SARSA bootstraps on it as on every other step; as it is never executed, its
    // advice and bypasses are not counted.
    EpisodeRecord unexecuted;
    if constexpr (kObserve) before = record;
    const int next_action =
        decide<kType>(o.next, t + 1, t + 1 < parts_.max_steps ? record : unexecuted);

    parts_.learner.learn({state, action, reward, o.next, next_action, false});
    state = o.next;
    action = next_action;
  }
  return record;
}

template <bool kObserve>
EpisodeRecord InteractiveLoop::run_typed(StepObserver* observer) {
  switch (parts_.type) {
    case FeedbackType::evaluation:
      return run<kObserve, FeedbackType::evaluation>(observer);
    case FeedbackType::persistent:
      return run<kObserve, FeedbackType::persistent>(observer);
    case FeedbackType::advice:
      break;
  }
  return run<kObserve, FeedbackType::advice>(observer);
}

EpisodeRecord InteractiveLoop::run_episode() { return run_typed<false>(nullptr); }

EpisodeRecord InteractiveLoop::run_episode(std::vector<StepRecord>& trajectory) {
  trajectory.clear();
  TrajectoryRecorder recorder(trajectory);
  return run_typed<true>(&recorder);
}

EpisodeRecord InteractiveLoop::run_episode(StepObserver& observer) {
  return run_typed<true>(&observer);
}

}  // namespace irl
