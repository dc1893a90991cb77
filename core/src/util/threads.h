// Work on several threads: how many, and running a task pool on them.
#pragma once

#include <functional>

namespace irl {

/// threads, or every core when 0.
int resolve_threads(int threads);

/// Runs `work` on this thread and threads - 1 more, and joins them. `work` pulls its
/// tasks itself, so if the system refuses a thread the others simply do more.
void run_on_threads(int threads, const std::function<void()>& work);

}  // namespace irl
