#include "grid_world.h"

#include <algorithm>
#include <deque>

#include <fmt/format.h>

namespace irl::grid_world {

Cell step_clipped(Cell from, int move, int rows, int cols) {
  static constexpr int kRowDelta[] = {-1, 1, 0, 0};
  static constexpr int kColDelta[] = {0, 0, -1, 1};
  return {std::clamp(from.row + kRowDelta[move], 0, rows - 1),
          std::clamp(from.col + kColDelta[move], 0, cols - 1)};
}

GridWorld::GridWorld(int rows, int cols, Cell start, Cell goal, const Rule& rule)
    : rows_(rows), cols_(cols), goal_(goal) {
  std::vector<int> ids(static_cast<std::size_t>(rows * cols), kFailedState);
  auto id = [&](Cell c) -> int& { return ids[static_cast<std::size_t>(c.row * cols + c.col)]; };
  std::deque<Cell> queue;
  auto visit = [&](Cell c) {
    if (id(c) != kFailedState) return;
    id(c) = static_cast<int>(cells_.size());
    cells_.push_back(c);
    queue.push_back(c);
  };
  visit(start);
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int m = 0; m < kNumMoves; ++m) {
      const CellOutcome o = rule(c, m);
      if (!o.failed) visit(o.next);
    }
  }
  outcomes_.resize(cells_.size() * kNumMoves);
  for (std::size_t s = 0; s < cells_.size(); ++s)
    for (int m = 0; m < kNumMoves; ++m) {
      const CellOutcome o = rule(cells_[s], m);
      outcomes_[s * kNumMoves + m] = o.failed ? Outcome{kFailedState, o.reward, true}
                                              : Outcome{id(o.next), o.reward, o.terminal};
    }
}

void GridWorld::encode(int s, std::span<float> out) const {
  std::fill(out.begin(), out.begin() + rows_ + cols_, 0.0f);
  const Cell c = cells_[static_cast<std::size_t>(s)];
  out[static_cast<std::size_t>(c.row)] = 1;
  out[static_cast<std::size_t>(rows_ + c.col)] = 1;
}

std::string GridWorld::describe(int s) const {
  const Cell c = cells_[static_cast<std::size_t>(s)];
  return fmt::format("row {} col {}", c.row, c.col);
}

std::string_view GridWorld::action_name(int a) const {
  static constexpr const char* kNames[] = {"up", "down", "left", "right"};
  return kNames[a];
}

}  // namespace irl::grid_world
