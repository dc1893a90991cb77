// Pictures of the cleaning table (docs/method.md section 1) for irl replay: a front view drawn
// with OpenCV primitives, the table with its left and right sections (dirty: brown
// stains; clean: shiny), the home tray with the sponge, the goblet and a two-link
// robot arm whose gripper reaches the hand position and holds what the hand holds.
// A step is drawn as a motion from the state before it to the state after it, so
// that a video can interpolate frames in between.
#pragma once

#include <span>
#include <string>

#include <opencv2/core.hpp>

#include "cli/table_verdict.h"

namespace irl::cli {

/// The picture sizes: video frames are a scene over a caption panel; strip tiles
/// are the scene scaled down over a short caption.
inline constexpr int kSceneWidth = 800;
inline constexpr int kSceneHeight = 450;
inline constexpr int kCaptionHeight = 110;
inline constexpr int kFrameWidth = kSceneWidth;
inline constexpr int kFrameHeight = kSceneHeight + kCaptionHeight;
inline constexpr int kTileWidth = 320;
inline constexpr int kTileSceneHeight = 180;
inline constexpr int kTileCaptionHeight = 54;
inline constexpr int kTileHeight = kTileSceneHeight + kTileCaptionHeight;

/// The five state variables, in the numbering of docs/method.md section 1's table.
struct TableScene {
  int hand_object = 0;      ///< 0 free, 1 sponge, 2 goblet
  int hand_position = 2;    ///< 0 left, 1 right, 2 home
  int goblet_position = 0;  ///< 0 left, 1 right, 2 home (only while carried there)
  bool left_clean = false;
  bool right_clean = false;
};

/// Reads Environment::encode's 13 components (handObject, handPosition,
/// gobletPosition, leftSide, rightSide, one-hot each); an InputError if a variable is
/// not one-hot.
TableScene decode_table(std::span<const float> encoding);

/// The cleaning table's actions, in the order of docs/method.md section 1.
enum class TableAction { go_left, go_right, go_home, grasp, place, wipe, abort };

/// One step as a motion: `t` runs from 0 (the state before) to 1 (the state after).
/// A failed step has no state after; the picture then stays at `from`.
struct StepMotion {
  TableScene from, to;
  TableAction action = TableAction::go_home;
  bool failed = false;
  double t = 1;
};

/// What a frame's caption says; the replay command composes the words.
struct CaptionText {
  std::string title;             ///< experiment, point, agent, episode, step
  std::string action;            ///< the action's name as the environment writes it
  bool advised = false;          ///< the action came from accepted advice
  /// What became of advice that was not taken ("nobody answered", "advice below
  /// theta_min", "your advice go_left predicted to fail"); "" when none was asked for.
  std::string advice_note;
  int bypasses = 0;              ///< candidates the affordance model bypassed
  std::string values;            ///< reward and return so far
  std::string detail;            ///< the state in words
};

/// The scene alone, kSceneWidth x kSceneHeight, 8-bit BGR.
cv::Mat draw_scene(const StepMotion& motion, Verdict verdict);

/// A video frame: the scene over its caption panel, kFrameWidth x kFrameHeight.
cv::Mat draw_frame(const StepMotion& motion, Verdict verdict, const CaptionText& caption);

/// A strip tile: the scene scaled down over `line1` and `line2`, kTileWidth x
/// kTileHeight, framed in the verdict's colour.
cv::Mat draw_tile(const StepMotion& motion, Verdict verdict, const std::string& line1,
                  const std::string& line2, bool advised);

/// A band of `width` x `height` with `text`, for the strip's heading.
cv::Mat draw_heading(int width, int height, const std::string& text, Verdict verdict);

}  // namespace irl::cli
