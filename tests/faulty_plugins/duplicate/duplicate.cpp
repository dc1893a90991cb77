// Built twice (DUPLICATE_VERSION "a" and "b"): two plugins that claim the same kind
// and name as the real SARSA, a clash the registry must report with both files.
#include "irl/tabular.h"

namespace {
struct NextGreedy {
  static double next_value(const irl::QTable& q, const irl::Experience& e) {
    return q.max(e.next_state);
  }
};
const irl::Descriptor& describe_plugin() {
  static const irl::Descriptor d{irl::kApiVersion,
                                 irl::Kind::learner,
                                 "sarsa",
                                 DUPLICATE_VERSION,
                                 "a second learner named sarsa",
                                 irl::tabular_params(),
                                 &irl::TabularLearner<NextGreedy>::create};
  return d;
}
}  // namespace
IRL_PLUGIN(describe_plugin)
