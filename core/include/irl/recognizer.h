// The recognizer kind: one modality's recogniser (speech, gestures) gives a label
// and a confidence for one recording (docs/method.md section 3). Recognisers run before the
// loop: the host computes their predictions for a bank of recordings once, caches
// them, and the loop only samples from them.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "irl/plugin.h"
#include "irl/prediction.h"
#include "irl/stream.h"

namespace irl {

/// One labelled recording of a bank (see recording_bank.h).
struct Recording {
  std::filesystem::path file;
  /// The advice class (an action of the environment), or kNoLabel for a recording of
  /// none (the manifest's class `none`): motion or speech that is no advice, which a
  /// recogniser should answer with no label or a low confidence. Recognisers may learn
  /// from such recordings (gesture_gwr does) or ignore them.
  int label = 0;
  std::string speaker;  ///< the speaker or subject
  int take = 0;
  bool test = false;  ///< in the test split (recordings never trained on)
};

/// Not thread-safe: the host gives every worker thread an instance of its own.
class IRL_API Recognizer : public Plugin {
 public:
  /// Learns from the training recordings; recognisers that need none ignore them.
  virtual void train(std::span<const Recording> recordings) { (void)recordings; }
  /// Recognises one recording. A file that cannot be read as this modality's input
  /// throws std::invalid_argument naming the file and what was found.
  virtual Recognition recognize(const std::filesystem::path& file) = 0;
  /// Recognises one recording of a bank, whose class the host knows: the host's path
  /// for banks (irl run, irl recognizer eval). A recogniser of a signal answers from the
  /// file alone (this default); simulated_recognizer, whose answers come from dials
  /// instead of signal processing, draws its answer from the recording's class.
  virtual Recognition recognize_recording(const Recording& recording) {
    return recognize(recording.file);
  }
  /// A stream of this modality's live input (irl/stream.h), or nullptr: a recogniser
  /// without one cannot be a live session's camera modality. The stream lives no longer
  /// than the recogniser.
  virtual std::unique_ptr<RecognizerStream> stream() { return nullptr; }
  /// A recording file as a live source would give it, chunk by chunk, with the time a
  /// person takes before and after (standing still, silence); empty for a recogniser
  /// without a stream. Throws std::invalid_argument as recognize() does.
  virtual std::vector<Chunk> replay(const std::filesystem::path& file) {
    (void)file;
    return {};
  }
};

}  // namespace irl
