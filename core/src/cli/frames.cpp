// The captions around a view's scene: a video frame's panel (step, action, advice,
// reward, return, state) and a strip tile's two lines, and the strip's heading.
#include "cli/frames.h"

#include <algorithm>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "irl/view_drawing.h"
#include "util/errors.h"

namespace irl::cli {

using cv::Scalar;
using drawing::kAmber;
using drawing::kGreen;
using drawing::kInk;
using drawing::label;
using drawing::put;
using drawing::verdict_colour;

std::unique_ptr<View> view_of(const PluginChoice& choice, const Environment& env,
                              const std::string& command) {
  const Descriptor& d = choice.descriptor();
  if (d.view == nullptr)
    throw InputError(fmt::format(
        "{} draws an environment through its view, and environment '{}' has none (`irl "
        "plugins` lists the environments with one; docs/plugins.md, \"Views\")",
        command, d.name));
  std::unique_ptr<View> view = d.view(env);
  if (view == nullptr)
    throw PluginError(fmt::format("{}: plugin '{}' made no view", choice.entry->file.string(), d.name));
  return view;
}

namespace {

Canvas canvas_of(cv::Mat& m) {
  return {m.data, m.cols, m.rows, m.step[0]};
}

}  // namespace

cv::Mat draw_scene(const View& view, const Motion& motion) {
  cv::Mat scene(kSceneHeight, kSceneWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  view.draw(motion, canvas_of(scene));
  return scene;
}

cv::Mat draw_frame(const View& view, const Motion& motion, const CaptionText& c) {
  cv::Mat frame(kFrameHeight, kFrameWidth, CV_8UC3);
  cv::Mat scene = frame(cv::Rect(0, 0, kSceneWidth, kSceneHeight));
  view.draw(motion, canvas_of(scene));
  const Verdict verdict = motion.verdict;
  cv::Mat panel = frame(cv::Rect(0, kSceneHeight, kFrameWidth, kCaptionHeight));
  panel.setTo(Scalar(44, 36, 32));
  put(panel, c.title, {16, 26}, 0.55, Scalar(200, 200, 200));
  const Scalar white(255, 255, 255);
  put(panel, c.action, {16, 62}, 1.0, verdict == Verdict::none ? white : verdict_colour(verdict),
      2);
  int base = 0;
  int x = 28 + cv::getTextSize(c.action, cv::FONT_HERSHEY_SIMPLEX, 1.0, 2, &base).width;
  if (c.advised) x += 8 + label(panel, "advised", {x, 60}, 0.55, kGreen, white);
  if (!c.advice_note.empty())
    x += 8 + label(panel, c.advice_note, {x, 60}, 0.55, Scalar(110, 110, 110), white);
  if (c.bypasses > 0)
    x += 8 + label(panel, "bypassed " + std::to_string(c.bypasses), {x, 60}, 0.55, kAmber, kInk);
  int vw = cv::getTextSize(c.values, cv::FONT_HERSHEY_SIMPLEX, 0.65, 1, &base).width;
  put(panel, c.values, {kFrameWidth - 16 - vw, 60}, 0.65, white);
  put(panel, c.detail, {16, 94}, 0.5, Scalar(170, 190, 200));
  return frame;
}

cv::Mat draw_tile(const View& view, const Motion& motion, const std::string& line1,
                  const std::string& line2, bool advised) {
  const Verdict verdict = motion.verdict;
  cv::Mat tile(kTileHeight, kTileWidth, CV_8UC3, Scalar(250, 250, 250));
  cv::Mat scene;
  cv::resize(draw_scene(view, motion), scene, cv::Size(kTileWidth, kTileSceneHeight), 0, 0,
             cv::INTER_AREA);
  scene.copyTo(tile(cv::Rect(0, 0, kTileWidth, kTileSceneHeight)));
  const Scalar ink = verdict == Verdict::none ? kInk : verdict_colour(verdict);
  put(tile, line1, {8, kTileSceneHeight + 21}, 0.55, ink, 2);
  if (advised) {
    int base = 0;
    const int w = cv::getTextSize(line1, cv::FONT_HERSHEY_SIMPLEX, 0.55, 2, &base).width;
    label(tile, "advised", {16 + w, kTileSceneHeight + 21}, 0.45, kGreen, Scalar(255, 255, 255));
  }
  put(tile, line2, {8, kTileSceneHeight + 44}, 0.45, Scalar(90, 90, 90));
  cv::rectangle(tile, cv::Rect(0, 0, kTileWidth, kTileHeight), Scalar(210, 210, 210), 1);
  return tile;
}

cv::Mat draw_heading(int width, int height, const std::string& text, Verdict verdict) {
  cv::Mat band(height, width, CV_8UC3, Scalar(44, 36, 32));
  // A strip of one or two tiles is narrower than the heading: then two smaller lines.
  int base = 0;
  const int room = width - 24;
  const std::size_t cut = text.find(": ");
  if (cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.7, 2, &base).width <= room ||
      cut == std::string::npos) {
    put(band, text, {12, height / 2 + 8}, 0.7, Scalar(255, 255, 255), 2);
  } else {
    const std::string lines[] = {text.substr(0, cut + 1), text.substr(cut + 2)};
    for (int i = 0; i < 2; ++i) {
      const int w = cv::getTextSize(lines[i], cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &base).width;
      put(band, lines[i], {12, 17 + 18 * i}, std::min(0.5, 0.5 * room / std::max(w, 1)),
          Scalar(255, 255, 255));
    }
  }
  if (verdict != Verdict::none)
    cv::rectangle(band, cv::Rect(0, height - 5, width, 5), verdict_colour(verdict), cv::FILLED);
  return band;
}

}  // namespace irl::cli
