#include "grid_view.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "irl/view_drawing.h"

namespace irl::grid_world {

namespace {

using cv::Point;
using cv::Point2d;
using cv::Scalar;

const Scalar kBackground{236, 228, 222}, kFloor{250, 248, 246}, kLine{200, 192, 186};
const Scalar kHazard{58, 52, 150}, kStart{236, 214, 170}, kGoal{150, 214, 150};
const Scalar kAgent{32, 132, 240}, kAgentEdge{20, 80, 160}, kWind{150, 96, 40};

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

/// Where the grid lies on the canvas: its top-left corner and the side of a cell.
struct Layout {
  double x0 = 0, y0 = 0, side = 1;
  Point2d centre(Point2d cell) const {  // (row, col), fractional while moving
    return {x0 + (cell.y + 0.5) * side, y0 + (cell.x + 0.5) * side};
  }
  cv::Rect box(Cell c) const {
    return {static_cast<int>(std::lround(x0 + c.col * side)),
            static_cast<int>(std::lround(y0 + c.row * side)), static_cast<int>(std::lround(side)),
            static_cast<int>(std::lround(side))};
  }
};

Point2d at(Cell c) { return {static_cast<double>(c.row), static_cast<double>(c.col)}; }

/// Text of `scale` centred on `c`.
void centred(cv::Mat& img, const std::string& text, Point2d c, double scale, Scalar ink, int thick) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thick, &base);
  drawing::put(img, text, drawing::px(c + Point2d(-size.width / 2.0, size.height / 2.0)), scale,
               ink, thick);
}

}  // namespace

GridView::GridView(const GridWorld& world, Look look) : world_(world), look_(std::move(look)) {}

void GridView::draw(const Motion& motion, const Canvas& canvas) const {
  cv::Mat img = drawing::mat_of(canvas);
  img.setTo(kBackground);
  const int rows = world_.rows(), cols = world_.cols();
  // Room above for the verdict's label, below for the wind.
  const double top = canvas.height * 0.15, bottom = canvas.height * (look_.wind.empty() ? 0.05 : 0.14);
  Layout g;
  g.side = std::min((canvas.width * 0.95) / cols, (canvas.height - top - bottom) / rows);
  g.x0 = (canvas.width - g.side * cols) / 2;
  g.y0 = top;
  const double font = g.side / 70;

  const Cell start = world_.cell(0), goal = world_.goal();
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const Cell cell{r, c};
      const bool hazard = look_.hazard && look_.hazard(cell);
      const Scalar fill = hazard ? kHazard : cell == start ? kStart : cell == goal ? kGoal : kFloor;
      cv::rectangle(img, g.box(cell), fill, cv::FILLED);
      cv::rectangle(img, g.box(cell), kLine, 1);
    }
  if (look_.hazard) {
    // One word over the hazard's cells of the bottom row, where the cliff lies.
    int first = -1, last = -1;
    for (int c = 0; c < cols; ++c)
      if (look_.hazard({rows - 1, c})) {
        if (first < 0) first = c;
        last = c;
      }
    if (first >= 0)
      centred(img, "the cliff", g.centre({rows - 1.0, (first + last) / 2.0}), font,
              Scalar(235, 235, 250), 1);
  }
  centred(img, "S", g.centre(at(start)), 1.2 * font, drawing::kInk, 2);
  centred(img, "G", g.centre(at(goal)), 1.2 * font, drawing::kInk, 2);
  for (int c = 0; c < std::min<int>(cols, static_cast<int>(look_.wind.size())); ++c) {
    const int w = look_.wind[static_cast<std::size_t>(c)];
    if (w <= 0) continue;
    const Point2d foot = g.centre({rows - 0.5, static_cast<double>(c)}) + Point2d(0, g.side * 0.55);
    for (int k = 0; k < w; ++k) {
      const Point2d x = foot + Point2d((k - (w - 1) / 2.0) * g.side * 0.22, 0);
      cv::arrowedLine(img, drawing::px(x + Point2d(0, g.side * 0.35)), drawing::px(x), kWind,
                      std::max(2, static_cast<int>(g.side / 18)), cv::LINE_AA, 0, 0.4);
    }
    centred(img, std::to_string(w), foot + Point2d(0, g.side * 0.6), 0.8 * font, kWind, 1);
  }

  // The agent: towards the cell the move aims at, then on to where it ended.
  const bool failed = motion.to == kFailedState;
  const Cell from = world_.cell(motion.from);
  const Cell aimed = motion.action < 0 ? from : step_clipped(from, motion.action, rows, cols);
  const Cell to = failed ? aimed : world_.cell(motion.to);
  const double t = std::clamp(motion.t, 0.0, 1.0);
  Point2d where;
  if (motion.action < 0) {
    where = at(to);
  } else if (t <= 0.5 || to == aimed) {
    where = at(from) + (at(aimed) - at(from)) * smoothstep(std::min(1.0, 2 * t));
  } else if (std::abs(to.row - aimed.row) + std::abs(to.col - aimed.col) <= 2) {
    where = at(aimed) + (at(to) - at(aimed)) * smoothstep(2 * t - 1);  // the wind's push
  } else {
    where = at(to);  // sent back to the start
  }
  const Point centre = drawing::px(g.centre(where));
  const int radius = static_cast<int>(g.side * 0.32);
  cv::circle(img, centre, radius, kAgent, cv::FILLED, cv::LINE_AA);
  cv::circle(img, centre, radius, kAgentEdge, std::max(1, radius / 8), cv::LINE_AA);
  drawing::mark_verdict(img, motion.verdict);
}

}  // namespace irl::grid_world
