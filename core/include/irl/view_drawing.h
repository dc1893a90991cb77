// Drawing helpers for views (irl/view.h) and the host's captions, over OpenCV's
// imgproc (a view that includes this links opencv_imgproc): a canvas as a cv::Mat,
// anti-aliased text, label boxes and the colours that mark a verdict.
#pragma once

#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "irl/view.h"

namespace irl::drawing {

inline const cv::Scalar kRed{40, 40, 220}, kGreen{60, 170, 40}, kAmber{20, 160, 235};
inline const cv::Scalar kInk{40, 36, 34};

/// The canvas's pixels as an 8-bit BGR matrix (no copy).
inline cv::Mat mat_of(const Canvas& c) { return {c.height, c.width, CV_8UC3, c.bgr, c.stride}; }

/// The nearest pixel.
inline cv::Point px(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

/// Anti-aliased text, baseline at `at`.
inline void put(cv::Mat& img, const std::string& text, cv::Point at, double scale, cv::Scalar color,
                int thick = 1, int font = cv::FONT_HERSHEY_SIMPLEX) {
  cv::putText(img, text, at, font, scale, color, thick, cv::LINE_AA);
}

/// `text` on a filled box whose baseline starts at `at`; returns the box width.
inline int label(cv::Mat& img, const std::string& text, cv::Point at, double scale, cv::Scalar fill,
                 cv::Scalar ink) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  const cv::Rect box(at.x, at.y - size.height - 6, size.width + 12, size.height + base + 8);
  cv::rectangle(img, box, fill, cv::FILLED, cv::LINE_AA);
  put(img, text, {at.x + 6, at.y}, scale, ink);
  return box.width;
}

/// Red for failed, green for final, amber for cut off, ink otherwise.
inline cv::Scalar verdict_colour(Verdict v) {
  return v == Verdict::failed      ? kRed
         : v == Verdict::final     ? kGreen
         : v == Verdict::truncated ? kAmber
                                   : kInk;
}

/// The verdict over a scene: a frame in its colour and its word in the top-left corner
/// (the failed state also tinted red); nothing for Verdict::none.
inline void mark_verdict(cv::Mat& img, Verdict v) {
  if (v == Verdict::none) return;
  const cv::Scalar c = verdict_colour(v);
  if (v == Verdict::failed) {
    img.convertTo(img, -1, 0.78);
    img += kRed * 0.22;
  }
  cv::rectangle(img, cv::Rect(0, 0, img.cols, img.rows), c, 8);
  const char* text = v == Verdict::failed  ? "FAILED"
                     : v == Verdict::final ? "TASK DONE"
                                           : "MAX STEPS";
  label(img, text, {18, 44}, 0.9, c, cv::Scalar(255, 255, 255));
}

}  // namespace irl::drawing
