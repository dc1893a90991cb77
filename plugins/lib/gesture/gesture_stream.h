// The gesture recogniser's live input (irl/stream.h): skeleton frames, or depth images
// turned into skeletons by the depth hand tracker (depth_skeleton.h), are cut into
// gestures by the segmenter (gesture_segmenter.h); each gesture ends as a skeleton CSV
// for the session's bank, which the recogniser then reads as any bank recording.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "depth.h"
#include "depth_skeleton.h"
#include "gesture_segmenter.h"
#include "irl/stream.h"
#include "skeleton.h"

namespace irl::gesture {

/// A skeleton frame as a chunk_kind::skeleton chunk, and back: std::invalid_argument for a
/// chunk of another kind or size, or a value that is not finite.
Chunk skeleton_chunk(double t, const SkeletonFrame& frame);
SkeletonFrame skeleton_of(const Chunk& chunk);

class GestureStream final : public RecognizerStream {
 public:
  explicit GestureStream(SegmenterOptions options = {}) : segmenter_(options) {}
  StreamEvent feed(const Chunk& chunk) override;
  StreamEvent hold(bool down) override;
  /// Frames segmented at 30 fps so far.
  long frames() const { return segmenter_.frames(); }

 private:
  StreamEvent event_of(GestureSegmenter::Result r) const;
  /// The skeleton of a depth chunk through the tracker (made at the first one).
  SkeletonFrame track(const Chunk& chunk);

  GestureSegmenter segmenter_;
  std::optional<DepthSkeletonTracker> tracker_;
  Intrinsics intrinsics_;
};

/// A skeleton CSV, or a depth recording's folder through the tracker, as a camera in
/// front of a person gives it: chunk_kind::skeleton chunks at 30 fps with half a second of
/// standing still before and after (the segmenter learns the rest pose from it; in
/// depth the tracker's medians settle). std::invalid_argument from the readers.
std::vector<Chunk> replay_recording(const std::filesystem::path& file);

}  // namespace irl::gesture
