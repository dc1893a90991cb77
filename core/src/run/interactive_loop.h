// The interactive reinforcement learning loop of Cruz, Parisi and Wermter (2018),
// docs/method.md section 2: per decision the trainer may advise (with feedback probability),
// the advice is accepted when its confidence exceeds theta_min, otherwise the
// learner chooses; with probability eta the contextual-affordance model is
// available and a candidate predicted to fail is bypassed; the action is executed
// and the learner updates on-policy.
// How the agent uses what the trainer says is feedback.type (docs/trainers.md):
// advice (the paper's: the advised action is taken), evaluation (a rating of the last
// action added to the reward) or persistent (advice remembered per state and reused).
// A trainer with latency k delivers the advice asked for at decision t at decision t+k.
// This is the hot path: no allocation, no I/O, no lookups by name.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "feedback/feedback_channel.h"
#include "irl/affordance.h"
#include "irl/environment.h"
#include "irl/learner.h"
#include "irl/trainer.h"

namespace irl {

/// What one episode did (docs/method.md section 2, "per episode record").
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

/// How the agent uses the trainer's advice (feedback.type).
enum class FeedbackType {
  advice,      ///< the advised action is taken (policy shaping; the paper's)
  evaluation,  ///< +1 / -1 for the last action, times evaluation_weight, added to the reward
  persistent,  ///< advice is remembered for its state and reused when the state recurs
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
  FeedbackType type = FeedbackType::advice;
  double evaluation_weight = 1;  ///< evaluation: the weight of a +1 / -1 rating
  double retention = 1;          ///< persistent: chance that a remembered advice is used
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
  /// Advice on its way: the class the trainer advised (kNoAdvice: none) and the action
  /// it rates (evaluation).
  struct Pending {
    int advised = kNoAdvice;
    int action = 0;
  };

  /// The episode; `kObserve` and `kType` are template arguments so that the
  /// unobserved loop of the paper's advice, the hot path, compiles to exactly what
  /// it would be without observing or the other advice types.
  template <bool kObserve, FeedbackType kType>
  EpisodeRecord run(StepObserver* observer);
  template <bool kObserve>
  EpisodeRecord run_typed(StepObserver* observer);
  /// The action for `state` at decision `decision` of the episode: accepted advice
  /// (or, persistent, a remembered one), else the learner's choice; then the
  /// affordance step.
  template <FeedbackType kType>
  int decide(int state, int decision, EpisodeRecord& record);
  /// Counts advice `p` that the trainer meant as `advised`; its label when accepted
  /// (confidence above theta_min), else -1.
  int accept(const Prediction& p, int advised, EpisodeRecord& record) const;
  /// What reaches the agent at decision `decision`: the trainer is asked with the
  /// feedback probability about `state` (and `action`, for a rating); with latency k
  /// what it said k decisions ago arrives instead.
  Pending trainer_advice(int state, int action, int decision);
  /// evaluation: the rating that arrives after `action` was executed in `state` at
  /// step `t`, times its weight (0 when none arrives or it is not understood).
  double evaluation(int state, int action, int t, EpisodeRecord& record);
  /// persistent: the advice remembered for `state`, kept with probability retention;
  /// -1 when there is none or it is not kept.
  int recall(int state);
  /// docs/method.md section 2, step 2: while the candidate is predicted to fail, choose again
  /// among the actions not yet bypassed; if all are, the last candidate is taken.
  int bypass(int state, int candidate, EpisodeRecord& record);

  LoopParts parts_;
  ActionSet all_actions_;
  Rng rng_;
  Rng availability_;
  int latency_;                   ///< the trainer's, read once
  std::vector<Pending> pending_;  ///< latency: advice in transit, a ring of latency + 1
  std::vector<int> remembered_;   ///< persistent: the advised action per state, or -1
  int episode_ = 0;               ///< episodes begun, for the trainer
};

}  // namespace irl
