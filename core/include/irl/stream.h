// A recogniser's input as it arrives (docs/plugins.md, "Streams"): in a live session a
// source's chunks (one skeleton frame from the page's camera, one depth image from a
// depth camera, a block of audio from the page's microphone) are fed to the modality
// recogniser's stream one by one as they come, and the stream says when a recording
// begins, when it ends (handing the recording to the host, which saves it in the
// session's bank, with its recognition if the stream made it on the way, else the host
// recognises the saved file) and when one is abandoned. What a stream does between
// (segmenting motion, decoding speech while it is spoken) is the modality's own, so the
// host knows no modality's format.
//
// A recogniser offers a stream through Recognizer::stream(), and the chunks a recording
// of its bank would give as a live source through Recognizer::replay() (`irl live
// --sensor FILE`).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "irl/export.h"
#include "irl/prediction.h"

namespace irl {

/// The kinds of chunk the host's live sources give; a stream refuses kinds it does not
/// take (StreamEvent::why).
namespace chunk_kind {
/// One skeleton frame (docs/gestures.md, "Skeleton format"): 15 joints in the format's
/// order, each x, y, z (metres) and confidence: 60 values.
inline constexpr const char* skeleton = "skeleton";
/// One depth image (docs/gestures.md, "Depth format"): width, height, fx, fy, cx, cy
/// (pixels), then width x height depths in millimetres row by row (0: no reading).
inline constexpr const char* depth = "depth";
/// A block of audio: 16 kHz mono samples on the 16-bit scale (-32768 to 32767). The
/// page's push-to-talk or voice activity marks the utterance: hold(true) before its
/// first block, hold(false) after its last.
inline constexpr const char* audio = "audio";
}  // namespace chunk_kind

/// One chunk of a live source's input.
struct Chunk {
  double t = 0;       ///< source time, seconds (increasing)
  std::string kind;   ///< chunk_kind::skeleton, chunk_kind::depth
  std::vector<double> values;
};

/// What a chunk (or the page's hold button) made of the stream.
struct StreamEvent {
  enum class Kind {
    none,       ///< nothing begun or ended
    began,      ///< a recording began (a gesture left rest, speech started)
    ended,      ///< a recording ended: `save` writes it
    abandoned,  ///< the recording begun is dropped (no advice)
  };
  Kind kind = Kind::none;
  /// ended: writes the recording, a file of the recogniser's input format, at the path
  /// given (the host's session bank chooses it).
  std::function<void(const std::filesystem::path&)> save;
  /// ended: the recognition, if the stream made it while the input came (speech decoded
  /// as it is spoken); otherwise the host calls recognize() on the saved file.
  std::optional<Recognition> recognition;
  /// A sentence for the page with any kind: why a chunk was refused or a recording
  /// abandoned or truncated ("" when there is nothing to say).
  std::string why;
  /// The chunk showed what the modality watches for (a person tracked), for the
  /// source's progress lines.
  bool present = false;
};

/// Not thread-safe: one caller at a time (the host serialises its sources' chunks).
class IRL_API RecognizerStream {
 public:
  virtual ~RecognizerStream();
  /// Takes one chunk; returns the first event it caused. A chunk of a kind the stream
  /// does not take, of the wrong size or not later than the one before is refused with
  /// `why` set and nothing changed.
  virtual StreamEvent feed(const Chunk& chunk) = 0;
  /// The page's hold button pressed or released (hold to gesture; push to talk or the
  /// page's voice activity for speech): streams that segment by themselves may use it,
  /// streams of utterances begin and end a recording with it.
  virtual StreamEvent hold(bool down) {
    (void)down;
    return {};
  }
};

}  // namespace irl
