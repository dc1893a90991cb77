// The environment kind: a deterministic Markov decision process with enumerable
// states, whose model (step) other parts use directly: the oracle trainer plans on
// it and the affordance model learns from it.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "irl/plugin.h"
#include "irl/rng.h"

namespace irl {

/// The state id of a failed state: terminal, and not one of the enumerated states.
inline constexpr int kFailedState = -1;

/// The result of one action.
struct Outcome {
  int next = kFailedState;  ///< next state id, or kFailedState
  double reward = 0;
  bool terminal = false;  ///< the episode ends (final or failed state)

  bool failed() const { return next == kFailedState; }
};

/// States are ids 0..num_states()-1: every non-failed state the model reaches from
/// an initial state, also through transitions out of final states (which episodes
/// never take; see episode_states()). step() is the true model: deterministic and
/// free of side effects.
class IRL_API Environment : public Plugin {
 public:
  /// Number of non-failed states.
  virtual int num_states() const = 0;
  /// Number of actions (at most kMaxActions).
  virtual int num_actions() const = 0;
  /// An initial state; environments with one initial state ignore rng.
  virtual int initial_state(Rng& rng) const = 0;
  /// Every state initial_state() can return.
  virtual std::vector<int> initial_states() const = 0;
  /// The model: what action a does in state s.
  virtual Outcome step(int s, int a) const = 0;
  /// True for goal states (terminal, not failed).
  virtual bool is_final(int s) const = 0;
  /// Length of the state encoding (the cleaning table's 13 one-hot components).
  virtual int encoding_size() const = 0;
  /// Writes the encoding of state s into out (encoding_size() values).
  virtual void encode(int s, std::span<float> out) const = 0;
  /// A readable state ("hand=free@home goblet=left left=dirty right=dirty").
  virtual std::string describe(int s) const = 0;
  /// The action's name as the paper writes it ("go_left").
  virtual std::string_view action_name(int a) const = 0;
};

/// The states episodes can visit: breadth-first from the initial states, not
/// continuing past terminal transitions. The cleaning table has 53.
std::vector<int> episode_states(const Environment& env);

}  // namespace irl
