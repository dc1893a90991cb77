#include "feedback_channel.h"

#include <stdexcept>

namespace irl {

std::unique_ptr<FeedbackChannel> make_feedback_channel(const std::string& delivery) {
  if (delivery == "perfect") return std::make_unique<PerfectDelivery>();
  // The validator only admits known deliveries; reaching this is a host bug.
  throw std::logic_error("unknown feedback delivery '" + delivery + "'");
}

}  // namespace irl
