#include "cli/progress.h"

#include <fmt/format.h>

namespace irl::cli {

Progress::Progress(int points, std::int64_t episodes, bool quiet)
    : points_total_(points),
      episodes_total_(episodes),
      start_(std::chrono::steady_clock::now()),
      shown_([this] { return line(); }, quiet) {}

std::string Progress::line() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const auto done = episodes_.load();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
  const double left = rate > 0 ? static_cast<double>(episodes_total_ - done) / rate : 0;
  return fmt::format(
      "[irl] points {}/{}  episodes {}/{}  {:.0f} episodes/s  {:.1f} s elapsed, "
      "{:.1f} s left",
      points_done_.load(), points_total_, done, episodes_total_, rate, elapsed, left);
}

void Progress::point_done() {
  ++points_done_;
  shown_.refresh();
}

}  // namespace irl::cli
