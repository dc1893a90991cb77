// The interactive reinforcement learning loop of Cruz, Parisi and Wermter (2018),
// SPEC section 2: per decision the trainer may advise (with feedback probability),
// the advice is accepted when its confidence exceeds theta_min, otherwise the
// learner chooses; with probability eta the contextual-affordance model is
// available and a candidate predicted to fail is bypassed; the action is executed
// and the learner updates on-policy.
// This is the hot path: no allocation, no I/O, no lookups by name.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "feedback_channel.h"
#include "irl/affordance.h"
#include "irl/environment.h"
#include "irl/learner.h"
#include "irl/trainer.h"

namespace irl {

/// What one episode did (SPEC section 2, "per episode record").
struct EpisodeRecord {
  double ret = 0;  ///< sum of rewards
  std::int32_t steps = 0;
  bool success = false;  ///< entered a final state
  bool failure = false;  ///< entered a failed state
  std::int32_t advice_offered = 0;
  std::int32_t advice_accepted = 0;  ///< confidence above theta_min
  std::int32_t advice_correct = 0;   ///< accepted, and the label is the advised class
  std::int32_t bypasses = 0;         ///< actions bypassed by the affordance model
};

/// One executed decision of an episode, recorded for replays (irl replay).
struct StepRecord {
  int state = 0;            ///< the state the action was taken in
  int action = 0;           ///< the action executed
  int next = kFailedState;  ///< the state it led to (kFailedState: failed)
  double reward = 0;
  bool terminal = false;        ///< the episode ended here (final or failed state)
  bool advice_offered = false;  ///< the trainer advised on this decision
  bool advised = false;         ///< the candidate was the accepted advice (above theta_min)
  std::int32_t bypasses = 0;    ///< candidates the affordance model bypassed
};

/// Watches an episode step by step (irl replay records it, irl live paces and shows
/// it). Called on the agent's thread; may block (a paused live session).
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// Before `decided.action` is executed: its decision is known, its outcome fields
  /// (next, reward, terminal) are not yet.
  virtual void before_step(const StepRecord& decided) = 0;
  /// After it was executed, with its outcome.
  virtual void after_step(const StepRecord& step) = 0;
};

/// The parts one agent's loop calls; the loop owns none of them.
struct LoopParts {
  const Environment& environment;
  Learner& learner;
  Trainer& trainer;
  const FeedbackChannel& channel;
  double feedback_probability = 0;
  double theta_min = 0;
  int max_steps = 100;
  const Affordance* affordance = nullptr;  ///< none: no affordance step
  double eta = 0;                          ///< chance per decision that it is available
  /// The channel may hold advice nobody asked for (FeedbackChannel::volunteered);
  /// only live delivery does, so other runs never make the call.
  bool volunteered_advice = false;
};

/// The loop's random streams, to checkpoint and continue an agent (irl live).
struct LoopRandomState {
  std::array<std::uint64_t, 4> decisions{}, availability{};
};

class InteractiveLoop final {
 public:
  /// `seed` drives the decisions; `availability_seed` only the draws with eta, so
  /// that eta = 0 reproduces the run without affordances exactly.
  InteractiveLoop(const LoopParts& parts, std::uint64_t seed, std::uint64_t availability_seed);

  /// Runs one episode from an initial state and returns its record.
  EpisodeRecord run_episode();
  /// The same episode, also recording every executed step into `trajectory`
  /// (cleared first). The random draws are the same as run_episode()'s, so a
  /// recorded episode is the episode the agent would have run anyway.
  EpisodeRecord run_episode(std::vector<StepRecord>& trajectory);
  /// The same episode, with `observer` told of every step before and after it is
  /// executed (same random draws again).
  EpisodeRecord run_episode(StepObserver& observer);

  LoopRandomState random_state() const { return {rng_.state(), availability_.state()}; }
  void set_random_state(const LoopRandomState& s) {
    rng_.set_state(s.decisions);
    availability_.set_state(s.availability);
  }

 private:
  /// The episode; `kObserve` is a template argument so that the unobserved loop,
  /// the hot path, compiles to exactly what it would be without observing.
  template <bool kObserve>
  EpisodeRecord run(StepObserver* observer);
  /// The action for `state`: accepted advice, else the learner's choice; then the
  /// affordance step.
  int decide(int state, EpisodeRecord& record);
  /// SPEC section 2, step 2: while the candidate is predicted to fail, choose again
  /// among the actions not yet bypassed; if all are, the last candidate is taken.
  int bypass(int state, int candidate, EpisodeRecord& record);

  LoopParts parts_;
  ActionSet all_actions_;
  Rng rng_;
  Rng availability_;
};

}  // namespace irl
