#include "skeleton.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "irl/file_io.h"

namespace irl::gesture {

namespace {

constexpr std::string_view kHeader = "frame,joint,x,y,z,confidence";

[[noreturn]] void fail(const std::filesystem::path& file, std::size_t line,
                       const std::string& what) {
  throw std::invalid_argument(fmt::format("{}:{}: {}", file.string(), line, what));
}

/// Splits `line` at commas into exactly 6 fields, or fails.
std::array<std::string_view, 6> fields_of(std::string_view line, const std::filesystem::path& file,
                                          std::size_t number) {
  std::array<std::string_view, 6> fields;
  std::size_t count = 0, start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view field = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (count == fields.size())
      fail(file, number, fmt::format("more than 6 fields (expected {})", kHeader));
    fields[count++] = field;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (count != fields.size())
    fail(file, number, fmt::format("{} fields, expected 6 ({})", count, kHeader));
  return fields;
}

double number_of(std::string_view field, const char* column, const std::filesystem::path& file,
                 std::size_t line) {
  const std::optional<double> value = parse_double(field);
  if (!value) fail(file, line, fmt::format("{} '{}' is not a finite number", column, field));
  return *value;
}

int joint_of(std::string_view name, const std::filesystem::path& file, std::size_t line) {
  for (int j = 0; j < kJoints; ++j)
    if (kJointNames[j] == name) return j;
  fail(file, line,
       fmt::format("unknown joint '{}' (joints: head, neck, torso, left_/right_ shoulder, "
                   "elbow, hand, hip, knee, foot)",
                   name));
}

}  // namespace

SkeletonRecording read_skeleton_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open the skeleton recording");
  SkeletonRecording recording;
  std::string line;
  std::size_t number = 0;
  if (!std::getline(in, line))
    throw std::invalid_argument(file.string() + ": empty file (no header)");
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kHeader) fail(file, 1, fmt::format("header is '{}', expected '{}'", line, kHeader));
  std::array<bool, kJoints> seen{};
  int joints_seen = 0;
  std::size_t frame_line = 0;
  auto finish_frame = [&] {
    if (joints_seen == kJoints) return;
    for (int j = 0; j < kJoints; ++j)
      if (!seen[j])
        fail(file, frame_line,
             fmt::format("frame {} has no row for joint {} (every frame lists all 15 joints)",
                         recording.frames.size() - 1, kJointNames[j]));
  };
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto f = fields_of(line, file, number);
    const double frame_value = number_of(f[0], "frame", file, number);
    if (frame_value < 0 || frame_value != std::floor(frame_value) || frame_value > 1e7)
      fail(file, number, fmt::format("frame '{}' is not a frame number", f[0]));
    const auto frame = static_cast<std::size_t>(frame_value);
    if (frame != recording.frames.size() - 1 || recording.frames.empty()) {
      if (frame != recording.frames.size())
        fail(file, number,
             recording.frames.empty()
                 ? fmt::format("frames are numbered from 0, the first is {}", frame)
                 : fmt::format("frame {} after frame {}: frames must be in order, without gaps",
                               frame, recording.frames.size() - 1));
      if (!recording.frames.empty()) finish_frame();
      recording.frames.emplace_back();
      seen.fill(false);
      joints_seen = 0;
      frame_line = number;
    }
    const int joint = joint_of(f[1], file, number);
    if (seen[joint]) fail(file, number, fmt::format("joint {} twice in frame {}", f[1], frame));
    seen[joint] = true;
    ++joints_seen;
    JointSample& sample = recording.frames.back().joints[joint];
    sample.position = {number_of(f[2], "x", file, number), number_of(f[3], "y", file, number),
                       number_of(f[4], "z", file, number)};
    sample.confidence = number_of(f[5], "confidence", file, number);
    if (sample.confidence < 0 || sample.confidence > 1)
      fail(file, number, fmt::format("confidence {} outside [0, 1]", f[5]));
  }
  if (recording.frames.empty())
    throw std::invalid_argument(file.string() + ": no frames (only a header)");
  finish_frame();
  return recording;
}

void write_skeleton_csv(const std::filesystem::path& file, const SkeletonRecording& recording) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write");
  out << kHeader << '\n';
  for (std::size_t i = 0; i < recording.frames.size(); ++i)
    for (int j = 0; j < kJoints; ++j) {
      const JointSample& s = recording.frames[i].joints[j];
      out << fmt::format("{},{},{:.4f},{:.4f},{:.4f},{:.3f}\n", i, kJointNames[j], s.position.x(),
                         s.position.y(), s.position.z(), s.confidence);
    }
  if (!out.flush()) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace irl::gesture
