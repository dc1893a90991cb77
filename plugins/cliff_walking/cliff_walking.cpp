// Cliff walking, Sutton and Barto (2018), example 6.6: a 4 x 12 grid, start at the
// bottom left, goal at the bottom right, the cells between them on the bottom row
// are the cliff. -1 per step; stepping into the cliff gives -100 and sends the agent
// back to the start (the book's rule). With cliff_fails: true the cliff is a failed
// state instead (terminal, as the cleaning table's failed states), so that
// contextual affordances can learn to avoid it. The shortest path takes 13 steps.
//
// Parameters: cliff_fails (false), reward_step (-1), reward_cliff (-100).
#include "grid_view.h"
#include "grid_world.h"

namespace irl::cliff_walking {

using grid_world::Cell;
using grid_world::CellOutcome;

constexpr int kRows = 4, kCols = 12;
constexpr Cell kStart{3, 0}, kGoal{3, 11};

static bool is_cliff(Cell c) { return c.row == kRows - 1 && c.col > 0 && c.col < kCols - 1; }

static const Descriptor& describe_plugin() {
  static const Descriptor d{
      .api_version = kApiVersion,
      .kind = Kind::environment,
      .name = "cliff_walking",
      .version = "1.0.0",
      .doc = "cliff walking, Sutton and Barto (2018) example 6.6",
      .params =
          {
              boolean("cliff_fails", false,
                      "the cliff is a failed state instead of a way back to the start"),
              real("reward_step", -1.0, "reward of every step"),
              real("reward_cliff", -100.0, "reward of stepping into the cliff"),
          },
      .create = [](const CreateArgs& args) -> std::unique_ptr<Plugin> {
        const bool fails = args.params.get_bool("cliff_fails");
        const double step = args.params.get_real("reward_step");
        const double cliff = args.params.get_real("reward_cliff");
        return std::make_unique<grid_world::GridWorld>(
            kRows, kCols, kStart, kGoal, [=](Cell from, int move) {
              const Cell to = grid_world::step_clipped(from, move, kRows, kCols);
              if (is_cliff(to)) return CellOutcome{kStart, cliff, fails, false};
              return CellOutcome{to, step, false, to == kGoal};
            });
      },
      .task =
          "The agent walks from the bottom-left corner of a 4 x 12 grid to the bottom-right "
          "one, along a cliff that fills the bottom row between them. Every step earns "
          "reward_step; stepping into the cliff earns reward_cliff and sends the agent back "
          "to the start (with cliff_fails, it ends the episode as a failure).",
      .view = [](const Environment& env) -> std::unique_ptr<View> {
        return std::make_unique<grid_world::GridView>(
            static_cast<const grid_world::GridWorld&>(env), grid_world::Look{is_cliff, {}});
      }};
  return d;
}

IRL_PLUGIN(describe_plugin)

}  // namespace irl::cliff_walking
