// The grid worlds' view (irl/view.h): the grid seen from above, the start and the
// goal marked, the cells a plugin calls hazards (the cliff) dark red, each column's
// wind as arrows under the grid, and the agent as a disc that moves from cell to cell.
// A move is drawn in two halves: towards the cell the move aims at, then (when the
// outcome is elsewhere) pushed on to it by the wind, or, when that is far (the cliff's
// way back to the start), taken there at once. A move into a failed state ends in the
// cell it aimed at.
#pragma once

#include <functional>
#include <vector>

#include "irl/view.h"
#include "grid_world.h"

namespace irl::grid_world {

/// What a grid world plugin adds to the picture of its grid.
struct Look {
  std::function<bool(Cell)> hazard;  ///< cells drawn as the cliff (none if empty)
  std::vector<int> wind;             ///< upward wind per column (none if empty)
};

class GridView final : public View {
 public:
  GridView(const GridWorld& world, Look look);
  void draw(const Motion& motion, const Canvas& canvas) const override;

 private:
  const GridWorld& world_;
  Look look_;
};

}  // namespace irl::grid_world
