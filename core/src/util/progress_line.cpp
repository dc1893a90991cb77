#include "util/progress_line.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include <fmt/format.h>

namespace irl {

namespace {
constexpr std::chrono::milliseconds kTerminalInterval{250};
constexpr std::chrono::seconds kLogInterval{5};
}  // namespace

ProgressLine::ProgressLine(std::function<std::string()> line, bool quiet)
    : line_(std::move(line)), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {
  if (!quiet_) refresher_ = std::thread([this] { refresh_loop(); });
}

ProgressLine::~ProgressLine() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  stop_signal_.notify_all();
  if (refresher_.joinable()) refresher_.join();
  if (!quiet_) fmt::print(stderr, "{}\n", shown());
}

// On a terminal the line overwrites the last one (padded over a longer one before).
std::string ProgressLine::shown() const { return tty_ ? "\r" + line_() + "   " : line_(); }

void ProgressLine::refresh() {
  if (quiet_ || !tty_) return;
  std::lock_guard lock(mutex_);
  fmt::print(stderr, "{}", shown());
}

void ProgressLine::refresh_loop() {
  const auto interval =
      tty_ ? std::chrono::milliseconds(kTerminalInterval) : std::chrono::milliseconds(kLogInterval);
  std::unique_lock lock(mutex_);
  while (!stop_signal_.wait_for(lock, interval, [this] { return stopping_; })) {
    fmt::print(stderr, "{}{}", shown(), tty_ ? "" : "\n");
    std::fflush(stderr);
  }
}

}  // namespace irl
