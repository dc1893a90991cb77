// The feedback channel: how an advised class reaches the agent. It is the plug point
// for the recognisers and an integration rule (SPEC section 3); until they exist, the
// perfect delivery passes the advised class with confidence 1.
#pragma once

#include <memory>
#include <string>

#include "irl/prediction.h"
#include "irl/rng.h"

namespace irl {

class FeedbackChannel {
 public:
  virtual ~FeedbackChannel() = default;
  /// The (label, confidence) the agent perceives when the trainer advises `advised`.
  /// Called concurrently by every agent: implementations keep no mutable state.
  virtual Prediction deliver(int advised, Rng& rng) const = 0;
};

/// The advised class, confidence 1: a trainer whose advice is always understood.
class PerfectDelivery final : public FeedbackChannel {
 public:
  Prediction deliver(int advised, Rng&) const override { return {advised, 1.0}; }
};

/// The channel named by feedback.delivery.
std::unique_ptr<FeedbackChannel> make_feedback_channel(const std::string& delivery);

}  // namespace irl
