// The cleaning table in a front view with a little depth (an oblique projection).
// The robot stands behind the middle of the table and turns about its vertical axis
// (its waist) towards the hand's place, the two links bending in that vertical plane
// with the elbow up. A planar two-link arm drawn in the picture's plane would have to
// flip its elbow whenever the hand passed below its shoulder; turning the waist lets
// the arm sweep from one section to the other continuously.
#include "table_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "irl/view_drawing.h"

namespace irl::cleaning_table {

namespace {

using cv::Point;
using cv::Point2d;
using cv::Scalar;
using drawing::label;
using drawing::mark_verdict;
using drawing::put;
using drawing::px;
constexpr double kPi = std::numbers::pi;

/// A point of the world: x along the table (pixels at the middle depth), z depth
/// from the table's back edge (0) to its front edge (200), h height above the top.
struct World {
  double x = 0, z = 0, h = 0;
};

constexpr double kBackEdgeY = 305;  // the screen row of the table top's back edge
constexpr double kDepthScale = 0.4;

/// The oblique projection: depth moves a point down and spreads it slightly sideways.
Point2d screen(World w) {
  return {400 + (w.x - 400) * (0.94 + 0.06 * w.z / 200), kBackEdgeY + kDepthScale * w.z - w.h};
}

// Places: the left section, the right section, the home tray in front.
constexpr std::array<World, 3> kPlaces = {{{190, 100, 0}, {610, 100, 0}, {400, 150, 0}}};
// The robot stands right of the middle, so that reaching home (in front of the middle)
// its arm leans left instead of pointing at the viewer, hidden by its own column.
constexpr World kBase{470, -40, 0};
constexpr double kShoulderHeight = 205;
constexpr double kUpperArm = 205, kForearm = 205;
constexpr double kRaised = 118;         // wrist height while moving
constexpr double kGobletGrip = 72;      // wrist height that grips a standing goblet
constexpr double kSpongeGrip = 42;      // wrist height that grips the sponge on a surface
constexpr double kGripBelowWrist = 34;  // the goblet's bowl below the wrist
constexpr double kSpongeBelowWrist = 32;

const Scalar kWall{236, 228, 222}, kFloor{196, 190, 186}, kWood{112, 160, 206};
const Scalar kWoodDark{70, 110, 150}, kStain{28, 52, 88}, kStainLight{48, 84, 128};
const Scalar kShine{250, 244, 236}, kArm{32, 132, 240}, kArmDark{20, 80, 160};
const Scalar kJoint{70, 70, 78}, kSponge{70, 205, 250}, kScrub{70, 150, 60};
const Scalar kGlass{245, 228, 205}, kGlassEdge{150, 110, 80};

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

/// Progress of `t` within [a, b], eased.
double phase(double t, double a, double b) { return smoothstep((t - a) / (b - a)); }

/// One step between the states' variables; `failed`: no state after it.
struct Step {
  TableState from, to;
  int action = kGoHome;
  bool failed = false;
  double t = 1;
};

/// Everything the picture needs, resolved for one instant of a step.
struct Pose {
  World hand;          // the wrist
  double closure = 0;  // 0 open .. 1 closed
  int held = 0;        // what the gripper holds: 0 nothing, 1 sponge, 2 goblet
  int goblet_place = 0;
  double dirt[2] = {1, 1};  // left, right: 1 dirty .. 0 clean
};

/// The hand between places a and b at eased progress s: the waist turns and the
/// reach changes linearly, so the hand sweeps an arc around the robot.
World sweep(const World& a, const World& b, double s) {
  const double fa = std::atan2(a.z - kBase.z, a.x - kBase.x);
  const double fb = std::atan2(b.z - kBase.z, b.x - kBase.x);
  const double ra = std::hypot(a.x - kBase.x, a.z - kBase.z);
  const double rb = std::hypot(b.x - kBase.x, b.z - kBase.z);
  const double f = fa + s * (fb - fa), r = ra + s * (rb - ra);
  return {kBase.x + r * std::cos(f), kBase.z + r * std::sin(f), kRaised};
}

/// The pose at time t of a step: the hand travels between places for go_*, goes
/// down and up for grasp and place (the object changes hands at the bottom), and
/// scrubs the section for wipe; a held goblet travels with the hand.
Pose pose_of(const Step& m) {
  const TableState& a = m.from;
  const TableState& b = m.failed ? m.from : m.to;
  const double t = std::clamp(m.t, 0.0, 1.0);
  Pose p;
  p.hand = kPlaces[static_cast<std::size_t>(a.hand_position)];
  p.hand.h = kRaised;
  p.held = a.hand_object;
  p.goblet_place = a.goblet_position;
  p.dirt[0] = a.left_clean ? 0 : 1;
  p.dirt[1] = a.right_clean ? 0 : 1;
  p.closure = a.hand_object == 0 ? 0 : 1;
  const bool at_goblet = a.hand_position == a.goblet_position && a.hand_object == 0;
  switch (m.action) {
    case kGoLeft:
    case kGoRight:
    case kGoHome:
      if (a.hand_position != b.hand_position) {
        p.hand = sweep(kPlaces[static_cast<std::size_t>(a.hand_position)],
                       kPlaces[static_cast<std::size_t>(b.hand_position)], smoothstep(t));
        p.hand.h += 30 * std::sin(kPi * t);
      }
      break;
    case kGrasp:
    case kPlace: {
      const bool grasp = m.action == kGrasp;
      const bool goblet = grasp ? at_goblet : a.hand_object == 2;
      const double low = goblet ? kGobletGrip : kSpongeGrip;
      const double down = phase(t, 0, 0.4) - phase(t, 0.6, 1);
      p.hand.h = kRaised + down * (low - kRaised);
      const double shut = phase(t, 0.4, 0.6);
      p.closure = grasp ? shut : 1 - shut;
      if (!m.failed && t >= 0.5) {
        p.held = b.hand_object;
        p.goblet_place = b.goblet_position;
      }
      // A failed grasp or place changes nothing: a held object stays held.
      if (m.failed) p.closure = a.hand_object != 0 ? 1 : grasp ? shut : 0;
      break;
    }
    case kWipe: {
      const double down = phase(t, 0, 0.2) - phase(t, 0.8, 1);
      p.hand.h = kRaised + down * (kSpongeGrip - kRaised);
      const double scrub = std::clamp((t - 0.2) / 0.6, 0.0, 1.0);
      p.hand.x += 55 * std::sin(3 * 2 * kPi * scrub);
      p.dirt[0] += ((b.left_clean ? 0 : 1) - p.dirt[0]) * scrub;
      p.dirt[1] += ((b.right_clean ? 0 : 1) - p.dirt[1]) * scrub;
      break;
    }
    case kAbort:
      p.hand.x += 10 * std::sin(6 * 2 * kPi * t) * (1 - t);
      break;
  }
  return p;
}

/// The elbow for the hand: two-link inverse kinematics in the vertical plane the
/// waist faces, the elbow above the line from shoulder to wrist.
World elbow_for(const World& hand) {
  const double f = std::atan2(hand.z - kBase.z, hand.x - kBase.x);
  const double r = std::hypot(hand.x - kBase.x, hand.z - kBase.z);
  const double dh = hand.h - kShoulderHeight;
  const double reach =
      std::clamp(std::hypot(r, dh), std::abs(kUpperArm - kForearm) + 1, kUpperArm + kForearm - 1);
  const double a = std::atan2(dh, r);
  const double b = std::acos((kUpperArm * kUpperArm + reach * reach - kForearm * kForearm) /
                             (2 * kUpperArm * reach));
  const double along = kUpperArm * std::cos(a + b);
  return {kBase.x + along * std::cos(f), kBase.z + along * std::sin(f),
          kShoulderHeight + kUpperArm * std::sin(a + b)};
}

/// Blends `overlay` over `img` inside `box` only: the overlays differ from the
/// picture there, and blending a whole frame for a goblet would cost 20 times more.
void blend(cv::Mat& img, const cv::Mat& overlay, double alpha, cv::Rect box) {
  box &= cv::Rect(0, 0, img.cols, img.rows);
  if (alpha <= 0 || box.empty()) return;
  cv::Mat roi = img(box);
  cv::addWeighted(overlay(box), alpha, roi, 1 - alpha, 0, roi);
}

/// A rectangle of the table top in world coordinates, as a screen polygon.
std::array<Point, 4> top_quad(double x0, double x1, double z0, double z1) {
  return {px(screen({x0, z0, 0})), px(screen({x1, z0, 0})), px(screen({x1, z1, 0})),
          px(screen({x0, z1, 0}))};
}

void draw_section(cv::Mat& img, int side, double dirt) {
  const double cx = kPlaces[static_cast<std::size_t>(side)].x;
  const auto q = top_quad(cx - 160, cx + 160, 14, 186);
  const cv::Rect box = cv::boundingRect(q) + cv::Size(2, 2);
  cv::fillConvexPoly(img, q.data(), 4, kWood * 0.9 + kShine * 0.1, cv::LINE_AA);
  // Dirt as stains of two browns, fading as the section is wiped.
  struct Stain {
    double dx, dz, rx, ry, angle;
  };
  constexpr Stain kStains[] = {{-95, 70, 30, 8, 12}, {-30, 130, 38, 10, -8}, {40, 65, 24, 6, 25},
                               {95, 125, 28, 8, 0},  {-60, 150, 14, 4, 0},   {10, 45, 14, 4, 18},
                               {120, 55, 10, 3, 0},  {-120, 140, 12, 4, -20}};
  if (dirt > 0) {
    cv::Mat stains = img.clone();
    for (std::size_t i = 0; i < std::size(kStains); ++i) {
      const Stain& s = kStains[i];
      cv::ellipse(stains, px(screen({cx + s.dx, s.dz, 0})), cv::Size(int(s.rx), int(s.ry)), s.angle,
                  0, 360, i % 2 ? kStainLight : kStain, cv::FILLED, cv::LINE_AA);
    }
    blend(img, stains, 0.85 * dirt, box);
  }
  // Clean: a glossy finish, streaks of light and two glints.
  if (dirt < 1) {
    cv::Mat shine = img.clone();
    cv::fillConvexPoly(shine, q.data(), 4, kShine, cv::LINE_AA);
    const Scalar white(255, 255, 255);
    for (int k = 0; k < 4; ++k) {
      const double x = cx - 100 + 62 * k;
      cv::line(shine, px(screen({x + 22, 20, 0})), px(screen({x - 8, 180, 0})), white, 5,
               cv::LINE_AA);
    }
    for (const World g : {World{cx + 80, 40, 0}, World{cx - 70, 150, 0}}) {
      const Point c = px(screen(g));
      cv::line(shine, c - Point(7, 0), c + Point(7, 0), white, 2, cv::LINE_AA);
      cv::line(shine, c - Point(0, 7), c + Point(0, 7), white, 2, cv::LINE_AA);
    }
    blend(img, shine, 0.8 * (1 - dirt), box);
  }
  cv::polylines(img, q, true, kWoodDark, 1, cv::LINE_AA);
}

/// The goblet with the middle of its bowl (where it is gripped) at g.
void draw_goblet(cv::Mat& img, Point2d g) {
  cv::Mat glass = img.clone();
  const cv::Rect box(px(g - Point2d(20, 55)), cv::Size(40, 62));
  cv::ellipse(glass, px(g - Point2d(0, 18)), cv::Size(17, 32), 0, 0, 180, kGlass, cv::FILLED,
              cv::LINE_AA);
  cv::ellipse(glass, px(g - Point2d(0, 18)), cv::Size(17, 5), 0, 0, 360, kGlass, cv::FILLED,
              cv::LINE_AA);
  blend(img, glass, 0.75, box);
  cv::ellipse(img, px(g - Point2d(0, 18)), cv::Size(17, 32), 0, 0, 180, kGlassEdge, 2, cv::LINE_AA);
  cv::ellipse(img, px(g - Point2d(0, 18)), cv::Size(17, 5), 0, 0, 360, kGlassEdge, 2, cv::LINE_AA);
  cv::line(img, px(g + Point2d(-9, -10)), px(g + Point2d(-7, 4)), Scalar(255, 255, 255), 2,
           cv::LINE_AA);
  cv::line(img, px(g + Point2d(0, 14)), px(g + Point2d(0, 36)), kGlassEdge, 3, cv::LINE_AA);
  cv::ellipse(img, px(g + Point2d(0, 37)), cv::Size(14, 4), 0, 0, 360, kGlass, cv::FILLED,
              cv::LINE_AA);
  cv::ellipse(img, px(g + Point2d(0, 37)), cv::Size(14, 4), 0, 0, 360, kGlassEdge, 2, cv::LINE_AA);
}

/// The sponge centred at c: a yellow block under a green scrubbing layer.
void draw_sponge(cv::Mat& img, Point2d c) {
  const cv::Rect body(px(c - Point2d(22, 9)), cv::Size(44, 19));
  cv::rectangle(img, body, kSponge, cv::FILLED, cv::LINE_AA);
  cv::rectangle(img, cv::Rect(px(c - Point2d(22, 9)), cv::Size(44, 6)), kScrub, cv::FILLED,
                cv::LINE_AA);
  cv::rectangle(img, body, kArmDark * 0.6, 1, cv::LINE_AA);
  for (int k = 0; k < 4; ++k)
    cv::circle(img, px(c + Point2d(-14 + 9 * k, 4 + (k % 2) * 2)), 1, kArmDark, cv::FILLED,
               cv::LINE_AA);
}

/// The gripper hanging from the wrist; the fingers close onto what is held.
void draw_gripper(cv::Mat& img, Point2d w, double closure, int held) {
  const double grip = held == 2 ? 19 : held == 1 ? 24 : 6;
  const double gap = 32 + closure * (grip - 32);
  cv::line(img, px(w), px(w + Point2d(0, 14)), kJoint, 8, cv::LINE_AA);
  cv::line(img, px(w + Point2d(-gap - 4, 14)), px(w + Point2d(gap + 4, 14)), kJoint, 7,
           cv::LINE_AA);
  for (const double side : {-1.0, 1.0}) {
    const Point2d top = w + Point2d(side * (gap + 2), 14);
    cv::line(img, px(top), px(top + Point2d(0, 30)), kArmDark, 6, cv::LINE_AA);
    cv::line(img, px(top + Point2d(0, 30)), px(top + Point2d(-side * 5, 34)), kArmDark, 5,
             cv::LINE_AA);
  }
}

void draw_link(cv::Mat& img, Point2d a, Point2d b, int width) {
  cv::line(img, px(a), px(b), kArmDark, width + 4, cv::LINE_AA);
  cv::line(img, px(a), px(b), kArm, width, cv::LINE_AA);
}

/// The column behind the table, which the table hides below its top.
void draw_column(cv::Mat& img) {
  const Point top = px(screen({kBase.x, kBase.z, kShoulderHeight}));
  // Grey, so that the orange links in front of it stand out.
  cv::rectangle(img, cv::Rect(top.x - 16, top.y, 32, 430 - top.y), kJoint, cv::FILLED);
  cv::rectangle(img, cv::Rect(top.x - 8, top.y, 10, 430 - top.y), kJoint * 1.5, cv::FILLED);
  cv::rectangle(img, cv::Rect(top.x - 40, 424, 80, 12), kJoint, cv::FILLED);
}

/// The links, turned towards the hand, the joints and the gripper.
void draw_arm(cv::Mat& img, const Pose& p) {
  const Point2d shoulder = screen({kBase.x, kBase.z, kShoulderHeight});
  const Point2d elbow = screen(elbow_for(p.hand));
  const Point2d wrist = screen(p.hand);
  draw_link(img, shoulder, elbow, 20);
  draw_link(img, elbow, wrist, 15);
  for (const auto& [joint, r] :
       {std::pair{shoulder, 20}, std::pair{elbow, 15}, std::pair{wrist, 10}}) {
    cv::circle(img, px(joint), r, kJoint, cv::FILLED, cv::LINE_AA);
    cv::circle(img, px(joint), r / 3, Scalar(160, 160, 170), cv::FILLED, cv::LINE_AA);
  }
  draw_gripper(img, wrist, p.closure, p.held);
}

/// What every picture shares: wall, floor, the robot's column, the table and the
/// names of its places; drawn once and copied, as filling a picture costs more.
const cv::Mat& background() {
  static const cv::Mat img = [] {
    cv::Mat b(kSceneHeight, kSceneWidth, CV_8UC3, kWall);
    cv::rectangle(b, cv::Rect(0, 412, kSceneWidth, kSceneHeight - 412), kFloor, cv::FILLED);
    draw_column(b);
    const auto top = top_quad(8, 792, 0, 200);
    const int front = top[2].y;
    cv::fillConvexPoly(b, top.data(), 4, kWood, cv::LINE_AA);
    cv::rectangle(b, cv::Rect(top[3].x, front, top[2].x - top[3].x, 18), kWoodDark, cv::FILLED);
    for (const int x : {top[3].x + 14, top[2].x - 32})
      cv::rectangle(b, cv::Rect(x, front + 18, 18, 430 - front - 18), kWoodDark * 0.8, cv::FILLED);
    const Point tray = px(screen(kPlaces[2]));
    cv::ellipse(b, tray, cv::Size(42, 13), 0, 0, 360, kJoint * 1.6, cv::FILLED, cv::LINE_AA);
    cv::ellipse(b, tray - Point(0, 2), cv::Size(36, 9), 0, 0, 360, kJoint * 2.2, cv::FILLED,
                cv::LINE_AA);
    const char* names[] = {"left section", "right section", "home"};
    for (std::size_t i = 0; i < 3; ++i) {
      int base = 0;
      const int w = cv::getTextSize(names[i], cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base).width;
      put(b, names[i], {static_cast<int>(screen(kPlaces[i]).x) - w / 2, front + 14}, 0.45,
          Scalar(225, 235, 245));
    }
    return b;
  }();
  return img;
}

}  // namespace

TableView::TableView(const CleaningTable& table) : table_(table) {}

void TableView::draw(const Motion& motion, const Canvas& canvas) const {
  const bool failed = motion.to == kFailedState;
  const Step step{table_.state(motion.from), table_.state(failed ? motion.from : motion.to),
                  motion.action < 0 ? kGoHome : motion.action, failed, motion.t};
  cv::Mat img = background().clone();
  const Pose p = pose_of(step);
  draw_section(img, 0, p.dirt[0]);
  draw_section(img, 1, p.dirt[1]);
  // Objects at rest, then the arm with what it holds in front of them.
  const Point2d wrist = screen(p.hand);
  if (p.held != 2)
    draw_goblet(img, screen(kPlaces[static_cast<std::size_t>(p.goblet_place)]) - Point2d(0, 38));
  if (p.held != 1) draw_sponge(img, screen(kPlaces[2]) - Point2d(0, 10));
  if (p.held == 1) draw_sponge(img, wrist + Point2d(0, kSpongeBelowWrist));
  if (p.held == 2) draw_goblet(img, wrist + Point2d(0, kGripBelowWrist));
  draw_arm(img, p);
  mark_verdict(img, motion.verdict);
  cv::Mat out = drawing::mat_of(canvas);
  if (out.size() == img.size())
    img.copyTo(out);
  else
    cv::resize(img, out, out.size(), 0, 0, cv::INTER_AREA);
}

}  // namespace irl::cleaning_table
