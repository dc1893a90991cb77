// The view role: an environment plugin may draw its states, so that `irl replay` and
// `irl live` can show what the agent does in it. A view draws the scene of one step
// as a motion (the state before it, the state after it and how far along the step
// is) into 8-bit BGR pixels; the host draws the captions around it. An environment
// without a view is trained and evaluated as any other; only the commands that draw
// refuse it, naming it.
//
// An environment plugin provides its view through Descriptor::view:
//
//   .view = [](const irl::Environment& env) -> std::unique_ptr<irl::View> {
//     return std::make_unique<MyView>(static_cast<const MyEnvironment&>(env)); },
//
// The host calls it only with an environment that the same descriptor's factory made.
// irl/view_drawing.h has OpenCV helpers for text and the verdict colours the host's
// captions use.
#pragma once

#include <cstddef>
#include <cstdint>

#include "irl/export.h"

namespace irl {

/// How a picture is marked: the failed state in red, the final state in green, an
/// episode cut off at max_steps in amber.
enum class Verdict { none, failed, final, truncated };

/// Pixels a view draws into: `height` rows of `width` 8-bit BGR pixels, `stride`
/// bytes apart. The host's scenes are kSceneWidth x kSceneHeight; a view draws any
/// size it is given (scaled to it).
struct Canvas {
  std::uint8_t* bgr = nullptr;
  int width = 0, height = 0;
  std::size_t stride = 0;
};

/// The host's scene size (video frames and the live page; strip tiles are scaled down).
inline constexpr int kSceneWidth = 800;
inline constexpr int kSceneHeight = 450;

/// One step as a motion: `t` runs from 0 (the state before) to 1 (the state after).
/// A still picture of a state has `action` -1 and `to` == `from`. A step into a failed
/// state has `to` == kFailedState: the view shows the attempt from `from`.
struct Motion {
  int from = 0;
  int to = 0;
  int action = -1;
  double t = 1;
  Verdict verdict = Verdict::none;  ///< how the picture is marked (the step's end)
};

class IRL_API View {
 public:
  virtual ~View();
  /// Draws the whole canvas: the scene of `motion`.
  virtual void draw(const Motion& motion, const Canvas& canvas) const = 0;
};

}  // namespace irl
