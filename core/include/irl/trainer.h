// The trainer kind: which action a teacher advises in a state. How the advice
// reaches the agent (perfectly, or through recorded speech and gestures and their
// recognisers) is the feedback channel's business, in core.
#pragma once

#include "irl/plugin.h"
#include "irl/rng.h"

namespace irl {

class IRL_API Trainer : public Plugin {
 public:
  /// The advised action (an advice class) for `state`.
  virtual int advise(int state, Rng& rng) = 0;
};

}  // namespace irl
