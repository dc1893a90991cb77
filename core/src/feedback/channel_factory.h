// Making a point's feedback channel from its feedback.delivery: the perfect delivery,
// or the recorded one (feedback/recorded_feedback.h). irl live makes its own
// (live/live_delivery.h).
#pragma once

#include <memory>

#include "config/experiment.h"
#include "feedback/feedback_channel.h"
#include "feedback/recorded_feedback.h"

namespace irl {

class Environment;

/// The channel of `point` (feedback.delivery). A point whose trainer never advises
/// (feedback.probability 0) gets the perfect one, never called. See
/// make_recorded_delivery for `predict`.
std::unique_ptr<FeedbackChannel> make_feedback_channel(const Point& point, const Environment& env,
                                                       bool predict,
                                                       const PredictionOptions& options);

}  // namespace irl
