// The PNG files of depth frames (depth.h), through libpng: OpenCV's imgcodecs, as
// Debian builds it, brings GDAL and some 130 other libraries into every process that
// links it (0.12 s to load on the 2-core machine of docs/performance.md), and the gesture
// library is linked by the gesture plugin, which every irl that lists its plugins loads.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core/mat.hpp>

namespace irl::gesture {

/// A PNG file as read: its bit depth and channels (a palette image counts as 3, as it
/// decodes to colour), and the pixels only when it is one channel of 16 bits.
struct DepthPng {
  bool read = false;  ///< false: not a PNG, or damaged (`error` says what libpng found)
  bool png = false;   ///< the file starts with PNG's signature
  int bit_depth = 0;
  int channels = 0;
  cv::Mat image;      ///< CV_16UC1, when bit_depth is 16 and channels 1
  std::string error;
};

/// Reads `file`; never throws for what the file holds (an image over 16384 pixels a
/// side is refused as damaged).
DepthPng read_depth_png(const std::filesystem::path& file);
/// Writes a CV_16UC1 image as a 16-bit grey PNG. False if the file cannot be written.
bool write_depth_png(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace irl::gesture
