#include <deque>

#include "irl/environment.h"

namespace irl {

std::vector<int> episode_states(const Environment& env) {
  std::vector<char> seen(static_cast<std::size_t>(env.num_states()), 0);
  std::vector<int> order;
  std::deque<int> queue;
  auto visit = [&](int s, bool expand) {
    if (seen[static_cast<std::size_t>(s)] != 0) return;
    seen[static_cast<std::size_t>(s)] = 1;
    order.push_back(s);
    if (expand) queue.push_back(s);
  };
  for (int s : env.initial_states()) visit(s, true);
  while (!queue.empty()) {
    const int s = queue.front();
    queue.pop_front();
    for (int a = 0; a < env.num_actions(); ++a) {
      const Outcome o = env.step(s, a);
      if (!o.failed()) visit(o.next, !o.terminal);
    }
  }
  return order;
}

}  // namespace irl
