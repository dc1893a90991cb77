#include "irl/optimal_policy.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>

namespace irl {

namespace {

/// An environment's true model, read once: the sweeps go over arrays instead of a
/// virtual call per state, action and sweep; and two environments with the same model
/// (every agent of a point has its own instance) share one value iteration.
struct Model {
  double gamma = 0;
  int num_actions = 0;
  std::vector<Outcome> outcomes;  // s * num_actions + a
  std::vector<char> final;

  bool operator==(const Model& o) const {
    if (gamma != o.gamma || num_actions != o.num_actions || final != o.final ||
        outcomes.size() != o.outcomes.size())
      return false;
    for (std::size_t i = 0; i < outcomes.size(); ++i)
      if (outcomes[i].next != o.outcomes[i].next || outcomes[i].reward != o.outcomes[i].reward ||
          outcomes[i].terminal != o.outcomes[i].terminal)
        return false;
    return true;
  }
};

struct Solved {
  Model model;
  std::vector<double> q;
  std::vector<int> best, second;
};

/// The last models solved in this process (a sweep's points may differ in their
/// environments: a few are kept, the oldest dropped).
constexpr std::size_t kKept = 8;
std::mutex solved_mutex;
std::deque<std::shared_ptr<const Solved>> solved;

}  // namespace

OptimalPolicy::OptimalPolicy(const Environment& env, double gamma)
    : num_actions_(env.num_actions()) {
  const int n = env.num_states();
  const auto actions = static_cast<std::size_t>(num_actions_);
  Model model{gamma, num_actions_, std::vector<Outcome>(static_cast<std::size_t>(n) * actions),
              std::vector<char>(static_cast<std::size_t>(n))};
  for (int s = 0; s < n; ++s) {
    model.final[static_cast<std::size_t>(s)] = env.is_final(s);
    for (int a = 0; a < num_actions_; ++a) model.outcomes[index(s, a)] = env.step(s, a);
  }
  {
    std::lock_guard lock(solved_mutex);
    for (const auto& known : solved)
      if (known->model == model) {
        q_ = known->q, best_ = known->best, second_ = known->second;
        return;
      }
  }

  std::vector<double> v(static_cast<std::size_t>(n), 0.0);
  auto q = [&](int s, int a) {
    const Outcome& o = model.outcomes[index(s, a)];
    return o.reward + (o.terminal ? 0.0 : gamma * v[static_cast<std::size_t>(o.next)]);
  };
  for (int sweep = 0; sweep < 100000; ++sweep) {
    double change = 0;
    for (int s = 0; s < n; ++s) {
      if (model.final[static_cast<std::size_t>(s)]) continue;
      double best = q(s, 0);
      for (int a = 1; a < num_actions_; ++a) best = std::max(best, q(s, a));
      change = std::max(change, std::abs(best - v[static_cast<std::size_t>(s)]));
      v[static_cast<std::size_t>(s)] = best;
    }
    if (change < 1e-13) break;
  }
  q_.resize(static_cast<std::size_t>(n) * actions);
  best_.resize(static_cast<std::size_t>(n));
  second_.resize(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) {
    for (int a = 0; a < num_actions_; ++a) q_[index(s, a)] = q(s, a);
    // Values within 1e-12 are equal: the lowest-numbered of equals wins.
    int best = 0;
    for (int a = 1; a < num_actions_; ++a)
      if (value(s, a) > value(s, best) + 1e-12) best = a;
    int second = best;
    for (int a = 0; a < num_actions_; ++a)
      if (a != best && (second == best || value(s, a) > value(s, second) + 1e-12)) second = a;
    best_[static_cast<std::size_t>(s)] = best;
    second_[static_cast<std::size_t>(s)] = second;
  }
  auto done = std::make_shared<Solved>(Solved{std::move(model), q_, best_, second_});
  std::lock_guard lock(solved_mutex);
  solved.push_back(std::move(done));
  if (solved.size() > kKept) solved.pop_front();
}

}  // namespace irl
