// The windy gridworld of Sutton and Barto (2018), example 6.5: a 7 x 10 grid, start
// at (row 3, column 0), goal at (3, 7); an upward wind of 0 0 0 1 1 1 2 2 1 0 cells
// per column (the column the move starts from) shifts every move; moves are clipped
// at the edges; -1 per step until the goal. The shortest path takes 15 steps.
//
// Parameters: reward_step (-1). Rows are numbered from the top (row 0).
#include "grid_view.h"
#include "grid_world.h"

namespace irl::windy_gridworld {

using grid_world::Cell;
using grid_world::CellOutcome;

constexpr int kRows = 7, kCols = 10;
constexpr int kWind[kCols] = {0, 0, 0, 1, 1, 1, 2, 2, 1, 0};
constexpr Cell kStart{3, 0}, kGoal{3, 7};

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::environment,
      .name = "windy_gridworld",
      .version = "1.0.0",
      .doc = "windy gridworld, Sutton and Barto (2018) example 6.5",
      .params = {real("reward_step", -1.0,
                      "reward of every step, the one reaching the goal included")},
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        const double reward = args.params.get_real("reward_step");
        return std::make_unique<grid_world::GridWorld>(
            kRows, kCols, kStart, kGoal, [reward](Cell from, int move) {
              Cell to = grid_world::step_clipped(from, move, kRows, kCols);
              to.row = std::max(0, to.row - kWind[from.col]);
              return CellOutcome{to, reward, false, to == kGoal};
            });
      },
      .task =
          "The agent crosses a 7 x 10 grid from (row 3, column 0) to the goal at (3, 7) "
          "while an upward wind in the middle columns (1 or 2 cells a move) pushes it off "
          "course. Every step, the one reaching the goal included, earns reward_step: the "
          "shortest way, 15 steps, earns the most.",
      .view = [](const Environment& env) -> std::unique_ptr<View> {
        return std::make_unique<grid_world::GridView>(
            static_cast<const grid_world::GridWorld&>(env),
            grid_world::Look{{}, std::vector<int>(std::begin(kWind), std::end(kWind))});
      }};
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::windy_gridworld
