// A plugin built for another API version: the host must refuse it by that reason.
#include "irl/learner.h"

namespace {
const irl::Descriptor& describe_plugin() {
  static const irl::Descriptor d{
      irl::kApiVersion + 1,
      irl::Kind::learner,
      "from_the_future",
      "9.9.9",
      "built for a newer host",
      {},
      [](const irl::CreateArgs&) -> std::unique_ptr<irl::Plugin> { return nullptr; }};
  return d;
}
}  // namespace
IRL_PLUGIN(describe_plugin)
