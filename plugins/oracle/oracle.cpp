// The oracle trainer of SPEC section 2: it knows the optimal policy, computed by
// value iteration on the environment's true model, and advises the optimal action
// (the lowest-numbered one when several are optimal) with probability
// `consistency`, otherwise a uniformly random other action.
//
// Parameters: consistency (1.0), gamma (0.9, the discount of the value iteration).
#include <cmath>
#include <vector>

#include "irl/environment.h"
#include "irl/trainer.h"

namespace irl::oracle {

class Oracle final : public Trainer {
 public:
  Oracle(const Environment& env, double consistency, double gamma)
      : num_actions_(env.num_actions()), consistency_(consistency) {
    const int n = env.num_states();
    std::vector<double> v(static_cast<std::size_t>(n), 0.0);
    auto q = [&](int s, int a) {
      const Outcome o = env.step(s, a);
      return o.reward + (o.terminal ? 0.0 : gamma * v[static_cast<std::size_t>(o.next)]);
    };
    for (int sweep = 0; sweep < 100000; ++sweep) {
      double change = 0;
      for (int s = 0; s < n; ++s) {
        if (env.is_final(s)) continue;
        double best = q(s, 0);
        for (int a = 1; a < num_actions_; ++a) best = std::max(best, q(s, a));
        change = std::max(change, std::abs(best - v[static_cast<std::size_t>(s)]));
        v[static_cast<std::size_t>(s)] = best;
      }
      if (change < 1e-13) break;
    }
    policy_.resize(static_cast<std::size_t>(n));
    for (int s = 0; s < n; ++s) {
      int best = 0;
      for (int a = 1; a < num_actions_; ++a)
        if (q(s, a) > q(s, best) + 1e-12) best = a;
      policy_[static_cast<std::size_t>(s)] = best;
    }
  }

  int advise(int state, Rng& rng) override {
    const int best = policy_[static_cast<std::size_t>(state)];
    if (consistency_ >= 1.0 || rng.uniform() < consistency_) return best;
    const int other = static_cast<int>(rng.below(static_cast<std::uint32_t>(num_actions_ - 1)));
    return other < best ? other : other + 1;
  }

 private:
  int num_actions_;
  double consistency_;
  std::vector<int> policy_;
};

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      kApiVersion,
      Kind::trainer,
      "oracle",
      "1.0.0",
      "advises the optimal action (value iteration on the true model), SPEC section 2",
      {
          real("consistency", 1.0, "probability that the advice is the optimal action")
              .probability(),
          real("gamma", 0.9, "discount of the value iteration").at_least(0).below(1),
      },
      [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        if (args.environment->num_actions() < 2 && args.params.get_real("consistency") < 1)
          throw std::invalid_argument("consistency < 1 needs at least two actions");
        return std::make_unique<Oracle>(*args.environment, args.params.get_real("consistency"),
                                        args.params.get_real("gamma"));
      }};
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::oracle
