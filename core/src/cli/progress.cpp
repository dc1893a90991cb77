#include "progress.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace irl::cli {

Progress::Progress(int points, std::int64_t episodes, bool quiet)
    : points_total_(points),
      episodes_total_(episodes),
      start_(std::chrono::steady_clock::now()),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0) {
  if (!quiet_ && tty_) refresher_ = std::thread([this] { refresh_loop(); });
}

Progress::~Progress() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  stop_signal_.notify_all();
  if (refresher_.joinable()) refresher_.join();
  if (!quiet_ && tty_) fmt::print(stderr, "\r{}\n", line());
}

std::string Progress::line() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const auto done = episodes_.load();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
  const double left = rate > 0 ? static_cast<double>(episodes_total_ - done) / rate : 0;
  return fmt::format(
      "[irl] points {}/{}  episodes {}/{}  {:.0f} episodes/s  {:.1f} s elapsed, "
      "{:.1f} s left   ",
      points_done_.load(), points_total_, done, episodes_total_, rate, elapsed, left);
}

void Progress::point_done(const std::string& id) {
  ++points_done_;
  if (quiet_) return;
  if (tty_) {
    std::lock_guard lock(mutex_);
    fmt::print(stderr, "\r{}", line());
  } else {
    fmt::print(stderr, "{} ({})\n", line(), id);
  }
}

void Progress::refresh_loop() {
  std::unique_lock lock(mutex_);
  while (
      !stop_signal_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stopping_; })) {
    fmt::print(stderr, "\r{}", line());
    std::fflush(stderr);
  }
}

}  // namespace irl::cli
