// A progress line on stderr, of whatever a long task counts. On a terminal it refreshes
// in place four times a second; otherwise (a log file, a Slurm task) it prints a
// complete line every few seconds, and one at the end, so that a log holds no carriage
// returns and grows slowly. `irl run`'s progress and the recognisers' use it.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace irl {

class ProgressLine final {
 public:
  /// Shows `line()` (called from a thread of its own: read atomics) until destroyed,
  /// then once more; shows nothing when `quiet`.
  ProgressLine(std::function<std::string()> line, bool quiet);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// On a terminal, shows the line now (after a step worth seeing); in a log, nothing.
  void refresh();

 private:
  std::string shown() const;
  void refresh_loop();

  std::function<std::string()> line_;
  bool quiet_, tty_;
  std::mutex mutex_;
  std::condition_variable stop_signal_;
  bool stopping_ = false;
  std::thread refresher_;
};

}  // namespace irl
