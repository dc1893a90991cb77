#include "motion_features.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace irl::gesture {

namespace {

/// Fills untracked entries with the last tracked value (the first one before any);
/// false when fewer than 2 entries are tracked.
bool hold(std::vector<Eigen::Vector3d>& values, const std::vector<bool>& tracked) {
  const auto first = std::find(tracked.begin(), tracked.end(), true);
  if (std::count(tracked.begin(), tracked.end(), true) < 2) return false;
  Eigen::Vector3d last = values[static_cast<std::size_t>(first - tracked.begin())];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (tracked[i])
      last = values[i];
    else
      values[i] = last;
  }
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// Summed frame-to-frame movement: how much a hand gestures.
double movement(const std::vector<Eigen::Vector3d>& p) {
  double m = 0;
  for (std::size_t i = 1; i < p.size(); ++i) m += (p[i] - p[i - 1]).norm();
  return m;
}

/// Features from the hand's position relative to the body, in body widths.
MotionFeatures features_of(std::vector<Eigen::Vector3d> relative, const FeatureOptions& o) {
  const int n = static_cast<int>(relative.size());
  std::vector<Eigen::Vector3d> smooth(relative.size());
  const int half = std::max(0, o.smoothing_frames / 2);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (int j = std::max(0, i - half); j <= std::min(n - 1, i + half); ++j, ++count)
      sum += relative[static_cast<std::size_t>(j)];
    smooth[static_cast<std::size_t>(i)] = sum / count;
  }
  MotionFeatures f;
  f.frames.resize(kFeatureSize, n);
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - o.velocity_span), b = std::min(n - 1, i + o.velocity_span);
    const Eigen::Vector3d v = b > a ? Eigen::Vector3d((smooth[static_cast<std::size_t>(b)] -
                                                       smooth[static_cast<std::size_t>(a)]) *
                                                      kFramesPerSecond / (b - a))
                                    : Eigen::Vector3d::Zero();
    f.frames.col(i).head<3>() = smooth[static_cast<std::size_t>(i)];
    f.frames.col(i).tail<3>() = o.velocity_weight * v;
  }
  // Rest: the mean of the first and the last few positions (trainers start and end at rest).
  const int k = std::max(1, std::min(5, n / 4));
  Eigen::Vector3d rest_start = Eigen::Vector3d::Zero(), rest_end = Eigen::Vector3d::Zero();
  for (int i = 0; i < k; ++i) {
    rest_start += smooth[static_cast<std::size_t>(i)] / k;
    rest_end += smooth[static_cast<std::size_t>(n - 1 - i)] / k;
  }
  f.active.assign(relative.size(), false);
  f.first_active = n;
  f.last_active = -1;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = smooth[static_cast<std::size_t>(i)];
    if ((p - rest_start).norm() > o.rest_distance && (p - rest_end).norm() > o.rest_distance) {
      f.active[static_cast<std::size_t>(i)] = true;
      f.first_active = std::min(f.first_active, i);
      f.last_active = i;
    }
  }
  if (f.last_active < 0) {  // no movement away from rest: the whole recording
    f.first_active = 0;
    f.last_active = n - 1;
  }
  return f;
}

}  // namespace

MotionFeatures skeleton_features(const SkeletonRecording& recording,
                                 const std::filesystem::path& file, const FeatureOptions& options) {
  const std::size_t n = recording.frames.size();
  if (n < 2)
    throw std::invalid_argument(
        fmt::format("{}: {} frame(s); a gesture needs at least 2", file.string(), n));
  auto track = [&](Joint j, std::vector<Eigen::Vector3d>& p, std::vector<bool>& t) {
    p.resize(n);
    t.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      p[i] = recording.frames[i][j].position;
      t[i] = recording.frames[i][j].tracked();
    }
  };
  std::vector<Eigen::Vector3d> torso, left, right, ls, rs;
  std::vector<bool> t_torso, t_left, t_right, t_ls, t_rs;
  track(Joint::torso, torso, t_torso);
  track(Joint::left_hand, left, t_left);
  track(Joint::right_hand, right, t_right);
  track(Joint::left_shoulder, ls, t_ls);
  track(Joint::right_shoulder, rs, t_rs);
  if (!hold(torso, t_torso))
    throw std::invalid_argument(
        fmt::format("{}: the torso is tracked in fewer than 2 frames", file.string()));
  std::vector<double> widths;
  for (std::size_t i = 0; i < n; ++i)
    if (t_ls[i] && t_rs[i]) widths.push_back((ls[i] - rs[i]).norm());
  const double width = median(widths);
  if (width < 0.05)
    throw std::invalid_argument(fmt::format(
        "{}: no frame with both shoulders tracked at a plausible width (needed for scale)",
        file.string()));
  const bool has_left = hold(left, t_left), has_right = hold(right, t_right);
  if (!has_left && !has_right)
    throw std::invalid_argument(fmt::format(
        "{}: no tracked hand (neither hand is tracked in 2 or more frames)", file.string()));
  const auto& hand_of = [&](std::size_t i, const std::vector<Eigen::Vector3d>& h) {
    return Eigen::Vector3d((h[i] - torso[i]) / width);
  };
  std::vector<Eigen::Vector3d> rel_left(n), rel_right(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (has_left) rel_left[i] = hand_of(i, left);
    if (has_right) rel_right[i] = hand_of(i, right);
  }
  const bool use_left = has_left && (!has_right || movement(rel_left) > movement(rel_right));
  return features_of(use_left ? rel_left : rel_right, options);
}

MotionFeatures depth_features(const HandTrack& track, const std::filesystem::path& folder,
                              const FeatureOptions& options) {
  const std::size_t n = track.frames.size();
  if (n < 2)
    throw std::invalid_argument(
        fmt::format("{}: {} frame(s); a gesture needs at least 2", folder.string(), n));
  if (track.body_scale < 0.05)
    throw std::invalid_argument(
        fmt::format("{}: no body width could be measured", folder.string()));
  std::vector<Eigen::Vector3d> relative(n);
  std::vector<bool> found(n);
  for (std::size_t i = 0; i < n; ++i) {
    relative[i] = track.frames[i].relative / track.body_scale;
    found[i] = track.frames[i].found;
  }
  if (!hold(relative, found))
    throw std::invalid_argument(
        fmt::format("{}: no tracked hand (found in fewer than 2 frames)", folder.string()));
  return features_of(std::move(relative), options);
}

}  // namespace irl::gesture
