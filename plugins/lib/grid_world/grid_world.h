// The shared part of the textbook grid worlds (Sutton and Barto 2018, examples 6.5
// and 6.6): cells, the four moves, the one-hot row and column encoding, readable
// states, and the enumeration of reachable cells into a transition table. A grid
// world plugin only supplies its rule for one move.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "irl/environment.h"

namespace irl::grid_world {

struct Cell {
  int row = 0, col = 0;
  bool operator==(const Cell&) const = default;
};

enum Move { kUp = 0, kDown, kLeft, kRight, kNumMoves };

/// What one move does: the next cell (or failure), its reward, whether it ends.
struct CellOutcome {
  Cell next;
  double reward = 0;
  bool failed = false;    ///< a failed state: terminal, no next cell
  bool terminal = false;  ///< the episode ends (the goal)
};

/// The cell one move away, clipped at the edges.
Cell step_clipped(Cell from, int move, int rows, int cols);

class GridWorld final : public Environment {
 public:
  using Rule = std::function<CellOutcome(Cell from, int move)>;

  /// States are the cells reachable from `start` under `rule`, numbered breadth-first.
  GridWorld(int rows, int cols, Cell start, Cell goal, const Rule& rule);

  int num_states() const override { return static_cast<int>(cells_.size()); }
  int num_actions() const override { return kNumMoves; }
  int initial_state(Rng&) const override { return 0; }
  std::vector<int> initial_states() const override { return {0}; }
  Outcome step(int s, int a) const override {
    return outcomes_[static_cast<std::size_t>(s) * kNumMoves + a];
  }
  bool is_final(int s) const override { return cells_[static_cast<std::size_t>(s)] == goal_; }
  int encoding_size() const override { return rows_ + cols_; }
  void encode(int s, std::span<float> out) const override;
  std::string describe(int s) const override;
  std::string_view action_name(int a) const override;

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  /// The cell of state s (state 0 is the start).
  Cell cell(int s) const { return cells_[static_cast<std::size_t>(s)]; }
  Cell goal() const { return goal_; }

 private:
  int rows_, cols_;
  Cell goal_;
  std::vector<Cell> cells_;
  std::vector<Outcome> outcomes_;
};

}  // namespace irl::grid_world
