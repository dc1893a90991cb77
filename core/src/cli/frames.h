// The pictures of irl replay and irl live: an environment's view (irl/view.h) draws
// the scene, this draws the words around it. Video frames are a scene over a caption
// panel; strip tiles are the scene scaled down over two short lines.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "config/experiment.h"
#include "irl/environment.h"
#include "irl/view.h"

namespace irl::cli {

inline constexpr int kCaptionHeight = 110;
inline constexpr int kFrameWidth = kSceneWidth;
inline constexpr int kFrameHeight = kSceneHeight + kCaptionHeight;
inline constexpr int kTileWidth = 320;
inline constexpr int kTileSceneHeight = 180;
inline constexpr int kTileCaptionHeight = 54;
inline constexpr int kTileHeight = kTileSceneHeight + kTileCaptionHeight;

/// The view of `env`, made by the environment plugin `choice`; an InputError naming
/// `command` and the environment when that plugin has no view.
std::unique_ptr<View> view_of(const PluginChoice& choice, const Environment& env,
                              const std::string& command);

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
cv::Mat draw_scene(const View& view, const Motion& motion);

/// A video frame: the scene over its caption panel, kFrameWidth x kFrameHeight.
cv::Mat draw_frame(const View& view, const Motion& motion, const CaptionText& caption);

/// A strip tile: the scene scaled down over `line1` and `line2`, kTileWidth x
/// kTileHeight, its first line in the verdict's colour.
cv::Mat draw_tile(const View& view, const Motion& motion, const std::string& line1,
                  const std::string& line2, bool advised);

/// A band of `width` x `height` with `text`, for the strip's heading.
cv::Mat draw_heading(int width, int height, const std::string& text, Verdict verdict);

}  // namespace irl::cli
