// The feedback channel: how an advised class reaches the agent. The perfect delivery
// passes the advised class with confidence 1; the recorded delivery
// (recorded_feedback.h) goes through recordings, recognisers and an integration rule
// (docs/method.md section 3).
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
  /// Advice given without being asked, for the decision now being made (live
  /// delivery: a person may advise before the agent asks). Called only when the
  /// loop's parts say the channel volunteers; true and `advice` set if there is some.
  virtual bool volunteered(Prediction& advice) const {
    (void)advice;
    return false;
  }
  /// A YAML block for the point's metadata.yaml describing the channel ("" for none).
  virtual std::string metadata_yaml() const { return ""; }
};

/// The advised class, confidence 1: a trainer whose advice is always understood.
class PerfectDelivery final : public FeedbackChannel {
 public:
  Prediction deliver(int advised, Rng&) const override { return {advised, 1.0}; }
};

}  // namespace irl
