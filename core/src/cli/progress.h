// The progress line of `irl run`, on stderr: points done, episodes per second and time
// left (shown as progress_line.h says: in place on a terminal, a line every few seconds
// in a log).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

#include "util/progress_line.h"

namespace irl::cli {

class Progress final {
 public:
  /// Total work: `points` points of `episodes` episodes (all agents) in all.
  Progress(int points, std::int64_t episodes, bool quiet);

  /// Episodes finished so far; the runner advances it.
  std::atomic<std::int64_t>& episodes() { return episodes_; }
  /// Call when a point is complete.
  void point_done();

 private:
  std::string line() const;

  int points_total_;
  std::atomic<int> points_done_{0};
  std::int64_t episodes_total_;
  std::atomic<std::int64_t> episodes_{0};
  std::chrono::steady_clock::time_point start_;
  ProgressLine shown_;  // last: stopped before the counters it reads go away
};

}  // namespace irl::cli
