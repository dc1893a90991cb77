#include "interactive_loop.h"

namespace irl {

InteractiveLoop::InteractiveLoop(const LoopParts& parts, std::uint64_t seed)
    : parts_(parts), all_actions_(ActionSet::first(parts.environment.num_actions())), rng_(seed) {}

int InteractiveLoop::decide(int state, EpisodeRecord& record) {
  if (parts_.feedback_probability > 0 && rng_.bernoulli(parts_.feedback_probability)) {
    ++record.advice_offered;
    const int advised = parts_.trainer.advise(state, rng_);
    const Prediction p = parts_.channel.deliver(advised, rng_);
    if (p.confidence > parts_.theta_min) {
      ++record.advice_accepted;
      record.advice_correct += p.label == advised ? 1 : 0;
      return p.label;
    }
  }
  // The affordance step (SPEC section 2, step 2) plugs in here.
  return parts_.learner.choose(state, all_actions_, rng_);
}

EpisodeRecord InteractiveLoop::run_episode() {
  EpisodeRecord record;
  const Environment& env = parts_.environment;
  int state = env.initial_state(rng_);
  int action = decide(state, record);
  for (int t = 0; t < parts_.max_steps; ++t) {
    const Outcome o = env.step(state, action);
    record.ret += o.reward;
    ++record.steps;
    if (o.terminal) {
      parts_.learner.learn({state, action, o.reward, 0, 0, true});
      record.failure = o.failed();
      record.success = !o.failed();
      break;
    }
    // On a truncated episode's last step the next action is still chosen, so that
    // SARSA bootstraps on it as on every other step.
    const int next_action = decide(o.next, record);
    parts_.learner.learn({state, action, o.reward, o.next, next_action, false});
    state = o.next;
    action = next_action;
  }
  return record;
}

}  // namespace irl
