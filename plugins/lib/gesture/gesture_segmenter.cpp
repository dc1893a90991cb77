#include "gesture_segmenter.h"

#include <cmath>

#include <fmt/format.h>

namespace irl::gesture {

namespace {


/// How fast a hand's rest pose follows the hand while no gesture is made (per frame).
constexpr double kRestFollow = 0.05;
/// Frames of a still body before the first gesture can begin.
constexpr int kRestLearning = 10;

/// The two hands relative to the torso in shoulder widths, if the body is tracked.
std::optional<std::array<Eigen::Vector3d, 2>> hands_of(const SkeletonFrame& f) {
  for (Joint j : {Joint::torso, Joint::left_shoulder, Joint::right_shoulder, Joint::left_hand,
                  Joint::right_hand})
    if (!f[j].tracked()) return std::nullopt;
  const double width = (f[Joint::left_shoulder].position - f[Joint::right_shoulder].position).norm();
  if (!(width > 0.05)) return std::nullopt;
  const Eigen::Vector3d torso = f[Joint::torso].position;
  return std::array<Eigen::Vector3d, 2>{(f[Joint::left_hand].position - torso) / width,
                                        (f[Joint::right_hand].position - torso) / width};
}

SkeletonFrame interpolate(const SkeletonFrame& a, const SkeletonFrame& b, double w) {
  SkeletonFrame out;
  for (int j = 0; j < kJoints; ++j) {
    const auto& ja = a.joints[j];
    const auto& jb = b.joints[j];
    if (ja.tracked() && jb.tracked())
      out.joints[j] = {(1 - w) * ja.position + w * jb.position,
                       std::min(ja.confidence, jb.confidence)};
    else
      out.joints[j] = w < 0.5 ? ja : jb;
  }
  return out;
}

}  // namespace

GestureSegmenter::Result GestureSegmenter::add(double t, const SkeletonFrame& frame) {
  Result first;
  if (last_t_ && !(t > *last_t_)) {
    first.why = fmt::format("refused a skeleton frame at t = {} s: not after the previous one ({} s)",
                            t, *last_t_);
    return first;
  }
  const double dt = 1.0 / kFramesPerSecond;
  if (!last_t_ || t - *last_t_ > o_.max_gap) {
    // Nothing in between is known: the gap counts as untracked frames, then this frame.
    if (last_t_) {
      const SkeletonFrame none{};
      for (double g = next_t_; g < t; g += dt) {
        Result r = step(none);
        if (first.event == Event::none) first = std::move(r);
      }
    }
    next_t_ = t;
  }
  const SkeletonFrame from = last_t_ ? last_ : frame;
  const double t0 = last_t_ ? *last_t_ : t;
  for (; next_t_ <= t + 1e-9; next_t_ += dt) {
    const double w = t > t0 ? (next_t_ - t0) / (t - t0) : 1.0;
    Result r = step(interpolate(from, frame, std::clamp(w, 0.0, 1.0)));
    if (first.event == Event::none) first = std::move(r);
  }
  last_t_ = t;
  last_ = frame;
  return first;
}

GestureSegmenter::Result GestureSegmenter::step(const SkeletonFrame& frame) {
  ++frames_;
  Result r;
  const auto hands = hands_of(frame);
  if (state_ == State::gesture) {
    current_.frames.push_back(frame);
    if (!hands) {
      if (++lost_ >= o_.lost_frames) {
        state_ = State::learning_rest;
        rest_count_ = 0;
        current_.frames.clear();
        r.event = Event::abandoned;
        r.why = "gesture abandoned: the body was not tracked for 0.5 s";
      }
      return r;
    }
    lost_ = 0;
    const double distance = ((*hands)[static_cast<std::size_t>(hand_)] - rest_[static_cast<std::size_t>(hand_)]).norm();
    back_ = distance < o_.rest_distance && !held_ ? back_ + 1 : 0;
    const int length = static_cast<int>(current_.frames.size());
    if (back_ >= o_.rest_frames) {
      const int moving = length - departure_ - back_;
      state_ = State::idle;
      preroll_.clear();
      if (moving < o_.min_frames) {
        current_.frames.clear();
        return r;
      }
      r.event = Event::ended;
      r.recording = std::move(current_);
      current_ = {};
      return r;
    }
    if (length >= o_.max_frames) {
      // Motion that never comes back to rest (walking about, sport, talking at length)
      // is no advice by the time limit alone: only a gesture the person marks with the
      // hold button is cut and recognised.
      state_ = State::wait_for_rest;
      const int limit = o_.max_frames / kFramesPerSecond;
      if (held_) {
        r.event = Event::truncated;
        r.why = fmt::format("gesture held longer than {} s: recognised from its first {} s",
                            limit, limit);
        r.recording = std::move(current_);
      } else {
        r.event = Event::abandoned;
        r.why = fmt::format("motion for {} s without a return to rest: not taken as a gesture",
                            limit);
      }
      current_ = {};
    }
    return r;
  }
  if (!hands) {
    preroll_.clear();
    return r;
  }
  auto distance = [&](int h) {
    return ((*hands)[static_cast<std::size_t>(h)] - rest_[static_cast<std::size_t>(h)]).norm();
  };
  if (state_ == State::wait_for_rest) {
    if (distance(0) < o_.rest_distance && distance(1) < o_.rest_distance) state_ = State::idle;
    return r;
  }
  if (state_ == State::learning_rest) {
    // The rest pose is where both hands stay still for a third of a second.
    if (rest_count_ == 0 || distance(0) > o_.rest_distance || distance(1) > o_.rest_distance) {
      rest_ = *hands;
      rest_count_ = 1;
    } else if (++rest_count_ >= kRestLearning) {
      state_ = State::idle;
      rest_known_ = true;
    }
    for (int h = 0; h < 2; ++h)
      rest_[static_cast<std::size_t>(h)] += kRestFollow * ((*hands)[static_cast<std::size_t>(h)] - rest_[static_cast<std::size_t>(h)]);
    preroll_.push_back(frame);
    if (static_cast<int>(preroll_.size()) > o_.preroll_frames) preroll_.pop_front();
    return r;
  }
  // Idle: a hand far enough from its rest pose begins a gesture.
  const int h = distance(0) >= distance(1) ? 0 : 1;
  if (distance(h) > o_.begin_distance) {
    state_ = State::gesture;
    hand_ = h;
    back_ = lost_ = 0;
    current_.frames.assign(preroll_.begin(), preroll_.end());
    departure_ = static_cast<int>(current_.frames.size());
    current_.frames.push_back(frame);
    r.event = Event::began;
    return r;
  }
  for (int k = 0; k < 2; ++k)
    if (distance(k) < o_.rest_distance)
      rest_[static_cast<std::size_t>(k)] += kRestFollow * ((*hands)[static_cast<std::size_t>(k)] - rest_[static_cast<std::size_t>(k)]);
  preroll_.push_back(frame);
  if (static_cast<int>(preroll_.size()) > o_.preroll_frames) preroll_.pop_front();
  return r;
}

GestureSegmenter::Result GestureSegmenter::hold(bool down) {
  Result r;
  if (down == held_) return r;
  held_ = down;
  if (down) {
    if (state_ == State::gesture) return r;  // begun by the hand: the release ends it
    state_ = State::gesture;
    back_ = lost_ = 0;
    current_.frames.assign(preroll_.begin(), preroll_.end());
    departure_ = static_cast<int>(current_.frames.size());
    r.event = Event::began;
    return r;
  }
  if (state_ != State::gesture) return r;  // abandoned or truncated while held
  // The hand may still be away: no new gesture begins before it has rested (or, if no
  // rest pose was learned yet, before one is).
  state_ = rest_known_ ? State::wait_for_rest : State::learning_rest;
  rest_count_ = 0;
  preroll_.clear();
  if (static_cast<int>(current_.frames.size()) - departure_ < o_.min_frames) {
    current_.frames.clear();
    r.why = fmt::format("gesture held for less than {:.1f} s: dropped",
                        o_.min_frames / kFramesPerSecond);
    return r;
  }
  r.event = Event::ended;
  r.recording = std::move(current_);
  current_ = {};
  return r;
}

}  // namespace irl::gesture
