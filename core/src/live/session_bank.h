// The utterances of a live session, kept as a bank (docs/live.md): every utterance
// the page sends is checked (16 kHz mono 16-bit PCM WAV, at most 30 s), saved as
// utterances/NNNN.wav with the exact bytes sent, and listed in manifest.csv in the
// bank format (path,class,speaker,take,split, then recognized,confidence), class
// being what the person meant: the recognised label unless they corrected it. An
// utterance without a class (nothing recognised, not corrected) is kept as a file
// but not listed. Recordings the person made when enrolling (docs/live.md,
// "Enrolment") are the train split, of the class they were asked for; every other one is
// the test split, so the session folder is a bank with the paper's protocol: one
// teacher, the takes they enrolled, then what they said while teaching. The manifest is rewritten through a temporary file on every
// change, so `irl run` and `irl recognizer eval` can read it at any time.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "irl/prediction.h"
#include "irl/recognizer.h"

namespace irl::live {

/// Where a bank's recordings and manifest go in the session folder.
struct BankLayout {
  std::string folder = "utterances", extension = "wav", manifest = "manifest.csv";
};

class SessionBank final {
 public:
  /// `dir` is the session folder; `speaker` names the person in the manifest. An
  /// existing manifest (a resumed session) is read back.
  SessionBank(std::filesystem::path dir, std::string speaker, std::vector<std::string> classes,
              BankLayout layout = {});

  /// Checks and saves one utterance; returns its number (from 1) and sets `file`. A
  /// recording that is no 16 kHz mono 16-bit WAV, is empty or lasts over 30 s throws
  /// std::invalid_argument saying so; nothing is saved then. So does one beyond the
  /// rate a person can speak at: kUtteranceBurst at once, then kUtterancesPerSecond.
  int add(std::span<const unsigned char> wav, std::filesystem::path& file);

  static constexpr double kUtteranceBurst = 10;
  static constexpr double kUtterancesPerSecond = 2;
  /// Counts one recording against add()'s rate limit (std::invalid_argument beyond it),
  /// for a recording streamed in and saved with add_file().
  void admit();
  /// Saves one recording that `write` writes to the path it is given (then renamed into
  /// place); returns its number and sets `file`. What `write` throws is passed on.
  int add_file(const std::function<void(const std::filesystem::path&)>& write,
               std::filesystem::path& file);
  /// What the recogniser heard.
  void recognized(int utterance, const Prediction& p);
  /// What the person meant; false if there is no such utterance.
  bool correct(int utterance, int label);
  /// Recording `id` is an enrolment take of class `label` (the train split); returns
  /// how many takes of that class there are now (0: no such recording).
  int enrol(int id, int label);
  /// The enrolment takes, as the recognisers train on them (speaker: the session's).
  std::vector<irl::Recording> train_takes() const;
  /// Utterances so far.
  int size() const;

  /// One recording as the page shows it: what was heard, and what the person meant if
  /// they corrected or confirmed it.
  struct Recording {
    int id = 0;  ///< from 1
    Prediction heard;
    int label = kNoLabel;  ///< what was meant
    bool corrected = false;
    bool train = false;  ///< an enrolment take
  };
  /// Every recording so far, in order (for a page that connects or reloads).
  std::vector<Recording> recordings() const;

 private:
  struct Entry {
    std::string path;
    int label = kNoLabel;  ///< what was meant
    Prediction heard;
    bool corrected = false;
    bool train = false;  ///< an enrolment take (the train split)
  };
  void write_manifest() const;  // lock held

  std::filesystem::path dir_;
  BankLayout layout_;
  // The rate limit of add(): a token bucket, full at start.
  double tokens_ = kUtteranceBurst;
  std::chrono::steady_clock::time_point refilled_ = std::chrono::steady_clock::now();
  std::string speaker_;
  std::vector<std::string> classes_;
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace irl::live
