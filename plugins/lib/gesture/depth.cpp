// Reader and writer of depth recording folders (depth.h). The reader refuses anything
// the hand tracker could misread, naming the file (and frame) at fault, because a bank
// of recordings is made by hand or by other tools and one bad frame should not surface
// as a wrong hand position many steps later.
#include "depth.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include "depth_png.h"
#include "irl/file_io.h"

namespace irl::gesture {

namespace {

namespace fs = std::filesystem;

constexpr const char* kIntrinsics = "intrinsics.yaml";
constexpr const char* kKeys[] = {"fx", "fy", "cx", "cy"};

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

std::string frame_name(std::size_t i) { return fmt::format("frame_{:05d}.png", i); }

std::string at(const fs::path& file, const YAML::Mark& mark) {
  if (mark.line < 0) return file.string();
  return fmt::format("{}:{}:{}", file.string(), mark.line + 1, mark.column + 1);
}

/// fx, fy, cx, cy of intrinsics.yaml; cx and cy are checked against the image size later.
Intrinsics read_intrinsics(const fs::path& folder) {
  const fs::path file = folder / kIntrinsics;
  if (!fs::is_regular_file(file))
    fail(
        fmt::format("{}: missing (a depth recording has an intrinsics.yaml with fx, fy, cx, cy in "
                    "pixels beside its frames)",
                    file.string()));
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    fail(fmt::format("{}: {}", at(file, e.mark), e.msg));
  } catch (const YAML::Exception& e) {
    fail(fmt::format("{}: cannot read: {}", file.string(), e.what()));
  }
  if (!root.IsMap())
    fail(fmt::format("{}: expected a mapping with fx, fy, cx, cy (pixels)", at(file, root.Mark())));
  std::vector<std::string> seen;
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys))
      fail(fmt::format("{}: unknown key '{}' (known: fx, fy, cx, cy)", at(file, entry.first.Mark()),
                       key));
    // yaml-cpp keeps the first of repeated keys; a second value is a mistake either way.
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      fail(fmt::format("{}: key '{}' given twice", at(file, entry.first.Mark()), key));
    seen.push_back(key);
  }
  double values[4];
  for (int i = 0; i < 4; ++i) {
    const YAML::Node node = root[kKeys[i]];
    if (!node) fail(fmt::format("{}: missing key '{}' (pixels)", file.string(), kKeys[i]));
    const std::string text = node.IsScalar() ? node.Scalar() : std::string();
    const std::optional<double> parsed = parse_double(text);
    if (!node.IsScalar() || !parsed)
      fail(fmt::format("{}: {} '{}' is not a finite number", at(file, node.Mark()), kKeys[i],
                       node.IsScalar() ? text : "(not a scalar)"));
    const double value = *parsed;
    if (i < 2 && value <= 0)
      fail(fmt::format("{}: {} is {}; focal lengths are positive (pixels)", at(file, node.Mark()),
                       kKeys[i], text));
    values[i] = value;
  }
  return {values[0], values[1], values[2], values[3]};
}

/// The frame numbers of the folder's frame_NNNNN.png files, checked to run from 0 without
/// gaps; other files are left alone.
std::size_t count_frames(const fs::path& folder) {
  std::map<std::size_t, fs::path> frames;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) != 0 || name.size() < 10 || name.substr(name.size() - 4) != ".png")
      continue;
    const std::string digits = name.substr(6, name.size() - 10);
    const bool numeric =
        !digits.empty() && digits.size() <= 9 &&
        std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!numeric || frame_name(std::stoul(digits)) != name)
      fail(fmt::format("{}: not a frame name; frames are frame_00000.png, frame_00001.png, ...",
                       entry.path().string()));
    frames.emplace(std::stoul(digits), entry.path());
  }
  if (frames.empty())
    fail(fmt::format("{}: no frames (expected frame_00000.png, frame_00001.png, ...)",
                     folder.string()));
  std::size_t expected = 0;
  for (const auto& [number, path] : frames) {
    if (number != expected)
      fail(fmt::format("{}: missing; frames are numbered from 0 without gaps ({})",
                       (folder / frame_name(expected)).string(),
                       expected == 0 ? "the first is " + path.filename().string()
                                     : frame_name(expected - 1) + " is followed by " +
                                           path.filename().string()));
    ++expected;
  }
  return expected;
}

}  // namespace

DepthRecording read_depth_recording(const fs::path& folder) {
  std::error_code error;
  if (!fs::exists(folder, error))
    fail(fmt::format("{}: no such depth recording folder", folder.string()));
  if (!fs::is_directory(folder, error))
    fail(
        fmt::format("{}: not a folder (a depth recording is a folder of frame_NNNNN.png and "
                    "intrinsics.yaml)",
                    folder.string()));
  DepthRecording recording;
  recording.intrinsics = read_intrinsics(folder);
  const std::size_t count = count_frames(folder);
  if (count == 1)
    fail(fmt::format("{}: only one frame ({}); a gesture recording has at least two",
                     folder.string(), frame_name(0)));
  recording.frames.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const fs::path file = folder / frame_name(i);
    const std::string where = fmt::format("{} (frame {})", file.string(), i);
    DepthPng png = read_depth_png(file);
    if (!png.png) fail(fmt::format("{}: cannot read as a PNG image", where));
    if (!png.read) fail(fmt::format("{}: cannot read the PNG: {}", where, png.error));
    if (png.image.empty())
      fail(
          fmt::format("{}: {}-bit image with {} channel{}; depth frames are one-channel 16-bit PNGs in "
                      "millimetres",
                      where, png.bit_depth, png.channels, png.channels == 1 ? "" : "s"));
    const cv::Mat& image = png.image;
    if (i > 0 && image.size() != recording.frames[0].size())
      fail(fmt::format("{}: {}x{} pixels, but {} is {}x{}", where, image.cols, image.rows,
                       frame_name(0), recording.frames[0].cols, recording.frames[0].rows));
    recording.frames.push_back(image);
  }
  const Intrinsics& k = recording.intrinsics;
  const cv::Size size = recording.frames[0].size();
  if (!(k.cx >= 0 && k.cx < size.width && k.cy >= 0 && k.cy < size.height))
    fail(fmt::format("{}: principal point (cx, cy) = ({}, {}) lies outside the {}x{} image of {}",
                     (folder / kIntrinsics).string(), k.cx, k.cy, size.width, size.height,
                     frame_name(0)));
  return recording;
}

void write_depth_recording(const fs::path& folder, const DepthRecording& recording) {
  fs::create_directories(folder);
  // Frames left from a longer recording written here before would be read back as ours.
  for (std::size_t i = recording.frames.size(); fs::exists(folder / frame_name(i)); ++i)
    fs::remove(folder / frame_name(i));
  for (std::size_t i = 0; i < recording.frames.size(); ++i) {
    const cv::Mat& frame = recording.frames[i];
    const fs::path file = folder / frame_name(i);
    if (frame.type() != CV_16UC1)
      throw std::invalid_argument(
          fmt::format("{} (frame {}): not a CV_16UC1 depth image", file.string(), i));
    if (!write_depth_png(file, frame))
      throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
  }
  const Intrinsics& k = recording.intrinsics;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "fx" << YAML::Value << k.fx << YAML::Key << "fy" << YAML::Value << k.fy;
  out << YAML::Key << "cx" << YAML::Value << k.cx << YAML::Key << "cy" << YAML::Value << k.cy;
  out << YAML::EndMap;
  const fs::path file = folder / kIntrinsics;
  std::FILE* f = std::fopen(file.string().c_str(), "w");
  if (f == nullptr) throw std::runtime_error(fmt::format("{}: cannot write", file.string()));
  const bool ok = std::fputs(out.c_str(), f) >= 0 && std::fputc('\n', f) != EOF;
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error(fmt::format("{}: write failed", file.string()));
}

}  // namespace irl::gesture
