#include "feedback/channel_factory.h"

#include <stdexcept>

#include "util/errors.h"

namespace irl {

std::unique_ptr<FeedbackChannel> make_feedback_channel(const Point& point, const Environment& env,
                                                       bool predict,
                                                       const PredictionOptions& options) {
  const std::string& delivery = point.feedback.delivery;
  if (delivery == "perfect" || point.feedback.probability == 0)
    return std::make_unique<PerfectDelivery>();
  if (delivery == "recorded") {
    auto channel = make_recorded_delivery(point, env, predict, options);
    return channel ? std::move(channel) : std::make_unique<PerfectDelivery>();
  }
  // irl live makes its own channel (live/live_delivery.h); validation passes.
  if (delivery == "live" && !predict) return std::make_unique<PerfectDelivery>();
  if (delivery == "live")
    throw InputError(
        "feedback.delivery 'live' needs a person: run it with `irl live FILE` (docs/live.md), "
        "or give another delivery (feedback.delivery=perfect)");
  // The validator only admits known deliveries; reaching this is a host bug.
  throw std::logic_error("unknown feedback delivery '" + delivery + "'");
}

}  // namespace irl
