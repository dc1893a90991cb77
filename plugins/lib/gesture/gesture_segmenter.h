// Gesture segmentation for a live camera (docs/gestures.md, gesture_stream.h):
// skeleton frames arrive at the source's rate and clock; they are resampled to the
// skeleton format's 30 frames per second, and a gesture is cut out where a hand leaves
// its rest pose and comes back, with rest frames before and after as the gesture banks'
// recordings have (the recogniser finds its active segment from them), or between the
// press and the release of the page's hold button. A hand's rest pose is where it
// stays while no gesture is made, relative to the torso in shoulder widths, as the
// recogniser's features measure it. Not thread-safe: one caller.
#pragma once

#include <deque>
#include <optional>
#include <string>

#include "skeleton.h"

namespace irl::gesture {

struct SegmenterOptions {
  double begin_distance = 0.5;  ///< shoulder widths from rest: a gesture begins
  double rest_distance = 0.3;   ///< within this of rest the hand is back (the recogniser's rest_distance)
  int rest_frames = 12;         ///< frames back at rest that end a gesture (kept in the recording)
  int preroll_frames = 15;      ///< rest frames before the departure kept in the recording
  int min_frames = 12;          ///< shorter gestures (departure to return) are dropped as twitches
  /// 10 s: motion this long without a return to rest is abandoned (no advice); a gesture
  /// marked by the hold button is cut here and delivered truncated.
  int max_frames = 300;
  int lost_frames = 15;         ///< the body untracked this long (0.5 s) abandons a gesture
  double max_gap = 0.5;         ///< seconds between frames beyond which nothing is interpolated
};

class GestureSegmenter final {
 public:
  enum class Event { none, began, ended, truncated, abandoned };
  struct Result {
    Event event = Event::none;
    SkeletonRecording recording;  ///< ended, truncated: the gesture at 30 fps
    std::string why;                       ///< abandoned, truncated: a sentence for the page
  };

  explicit GestureSegmenter(SegmenterOptions options = {}) : o_(options) {}

  /// Takes one frame at page time `t` (seconds). Returns the first event it caused (at
  /// most one gesture ends per frame at 30 fps or less; faster frames are resampled).
  /// A frame not later than the previous one is refused with `why` set and nothing changed.
  Result add(double t, const SkeletonFrame& frame);
  /// The page's button held while gesturing (docs/gestures.md, "Segmentation"): pressed,
  /// it begins a gesture at once (with the rest frames before, as the hand's departure
  /// does; a gesture the hand has begun goes on), and while it is held the hand's return
  /// to rest ends nothing; released, it ends the gesture at once. A gesture held for
  /// less than min_frames is dropped with `why` set. Returns began, ended or none.
  Result hold(bool down);
  /// A gesture is being made.
  bool in_gesture() const { return state_ == State::gesture; }
  /// Frames processed at 30 fps since the start (for tests and rates).
  long frames() const { return frames_; }

 private:
  enum class State { learning_rest, idle, gesture, wait_for_rest };
  Result step(const SkeletonFrame& frame);

  SegmenterOptions o_;
  State state_ = State::learning_rest;
  std::optional<double> last_t_;
  SkeletonFrame last_;
  double next_t_ = 0;  ///< the next 30 fps sample time
  std::deque<SkeletonFrame> preroll_;
  SkeletonRecording current_;
  std::array<Eigen::Vector3d, 2> rest_{};
  int rest_count_ = 0, back_ = 0, lost_ = 0, hand_ = 0, departure_ = 0;
  bool held_ = false, rest_known_ = false;
  long frames_ = 0;
};

}  // namespace irl::gesture
