#include "feedback_channel.h"

#include <stdexcept>

#include "recorded_feedback.h"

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
  // The validator only admits known deliveries; reaching this is a host bug.
  throw std::logic_error("unknown feedback delivery '" + delivery + "'");
}

}  // namespace irl
