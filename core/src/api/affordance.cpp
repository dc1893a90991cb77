#include "irl/affordance.h"

#include <algorithm>
#include <numeric>

namespace irl {

bool effect_is_failure(std::span<const float> effect) {
  return std::none_of(effect.begin(), effect.end(), [](float v) { return v > 0.5f; });
}

std::vector<AffordancePair> affordance_pairs(const Environment& env, double holdout,
                                             std::uint64_t seed) {
  std::vector<AffordancePair> pairs;
  for (int s : episode_states(env))
    for (int a = 0; a < env.num_actions(); ++a) pairs.push_back({s, a, false});
  const auto held = static_cast<std::size_t>(holdout * static_cast<double>(pairs.size()) + 0.5);
  if (held == 0) return pairs;
  // A seeded Fisher-Yates shuffle of the indices; the first `held` are held out.
  std::vector<std::size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  Rng rng(derive_seed(seed, 0x686f6c646f7574ULL));  // "holdout"
  for (std::size_t i = order.size() - 1; i > 0; --i)
    std::swap(order[i], order[rng.below(static_cast<std::uint32_t>(i + 1))]);
  for (std::size_t i = 0; i < std::min(held, pairs.size()); ++i) pairs[order[i]].held_out = true;
  return pairs;
}

void affordance_input(const Environment& env, int state, int action, std::span<float> input) {
  const auto n = static_cast<std::size_t>(env.encoding_size());
  env.encode(state, input.first(n));
  std::fill(input.begin() + static_cast<std::ptrdiff_t>(n), input.end(), 0.0f);
  input[n + static_cast<std::size_t>(action)] = 1.0f;
}

void affordance_target(const Environment& env, int state, int action, std::span<float> target) {
  const Outcome o = env.step(state, action);
  if (o.failed()) {
    std::fill(target.begin(), target.end(), 0.0f);
  } else {
    env.encode(o.next, target);
  }
}

AffordanceAccuracy evaluate_affordance(const Affordance& model, const Environment& env,
                                       const std::vector<AffordancePair>& pairs, bool held_out) {
  AffordanceAccuracy acc;
  const auto n = static_cast<std::size_t>(env.encoding_size());
  std::vector<float> predicted(n), target(n);
  double squares = 0;
  for (const auto& p : pairs) {
    if (p.held_out != held_out) continue;
    model.predict(p.state, p.action, predicted);
    affordance_target(env, p.state, p.action, target);
    const bool fails = env.step(p.state, p.action).failed();
    const bool predicted_fails = effect_is_failure(predicted);
    bool exact = fails == predicted_fails;
    for (std::size_t i = 0; i < n; ++i) {
      squares += (predicted[i] - target[i]) * (predicted[i] - target[i]);
      if (!fails && (predicted[i] > 0.5f) != (target[i] > 0.5f)) exact = false;
    }
    ++acc.pairs;
    acc.exact += exact;
    if (fails)
      (predicted_fails ? acc.fails_predicted_fails : acc.fails_predicted_ok)++;
    else
      (predicted_fails ? acc.ok_predicted_fails : acc.ok_predicted_ok)++;
  }
  acc.mean_squared_error = acc.pairs == 0 ? 0 : squares / (static_cast<double>(acc.pairs) * n);
  return acc;
}

}  // namespace irl
