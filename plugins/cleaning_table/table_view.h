// The cleaning table's view (irl/view.h): the table with its left and right sections
// (dirty: brown stains; clean: shiny), the home tray with the sponge, the goblet and a
// two-link robot arm whose gripper reaches the hand's place and holds what the hand
// holds. A step is drawn as a motion of the arm, so that a video can show frames in
// between its two states.
#pragma once

#include "irl/view.h"
#include "cleaning_table.h"

namespace irl::cleaning_table {

class TableView final : public View {
 public:
  explicit TableView(const CleaningTable& table);
  void draw(const Motion& motion, const Canvas& canvas) const override;

 private:
  const CleaningTable& table_;
};

}  // namespace irl::cleaning_table
