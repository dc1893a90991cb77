#include "util/threads.h"

#include <algorithm>
#include <system_error>
#include <thread>
#include <vector>

namespace irl {

void run_on_threads(int threads, const std::function<void()>& work) {
  std::vector<std::thread> pool;
  try {
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // Fewer threads than asked for: the ones running share the work.
  }
  work();
  for (auto& t : pool) t.join();
}

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace irl
