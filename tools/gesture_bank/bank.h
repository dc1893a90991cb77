// A gesture bank: every subject performs every chosen gesture `takes` times (and,
// with none_takes, each motion of none that many times); the first
// `train_subjects` subjects are the train split, the others the test split, so that
// test subjects are never trained on. Layout under the output folder:
//   skeleton/<subject>_<class>_<take>.csv   the tracked skeleton (skeleton.h)
//   manifest.csv                            path,class,speaker,take,split, then annotations
//                                           (at a level other than default, also
//                                           occluded_frames and difficulty)
//   depth/<subject>_<class>_<take>/         with --depth: frame_NNNNN.png, intrinsics.yaml
//   manifest_depth.csv                      with --depth: the same rows, path = the folder
//   bank.yaml                               the options it was made with
// The bank is written to a temporary folder beside the output and renamed into place
// when complete, so an interrupted run leaves no half bank (a run killed outright leaves
// its temporary folder, .<name>.tmp-<pid>, which the next run removes).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "difficulty.h"
#include "gestures.h"

namespace irl::gesture::synth {

struct BankOptions {
  std::filesystem::path out = "banks/gestures";
  std::uint64_t seed = 2018;
  int subjects = 10;
  int train_subjects = 4;
  int takes = 4;  ///< per subject and class
  std::vector<Gesture> classes{Gesture::go_left, Gesture::go_right, Gesture::go_home,
                               Gesture::grasp,   Gesture::place,    Gesture::wipe,
                               Gesture::abort};
  /// Recordings per subject of each motion of none (no command; manifest class none).
  int none_takes = 0;
  std::vector<Gesture> none_motions{Gesture::idle, Gesture::talk, Gesture::scratch, Gesture::cross};
  bool depth = false;  ///< also render depth recordings (depth_renderer.h)
  /// A level of difficulty.h, or "mixed" (every level, take by take); "default" makes
  /// the bank as it has always been made, without the two extra manifest columns.
  std::string difficulty{kDefaultDifficulty.name};
  int threads = 1;
  /// Set (from a signal handler, say) to stop early; write_bank then throws
  /// std::runtime_error and leaves nothing behind.
  const std::atomic<bool>* cancel = nullptr;
};

/// What is wrong with `options`, one message per problem (empty: nothing). Checks the
/// counts and that the output is either absent, an empty folder or an earlier bank
/// (a folder with the bank.yaml this tool writes), which is then replaced.
std::vector<std::string> check_bank_options(const BankOptions& options);

struct BankSummary {
  int recordings = 0, test_recordings = 0, frames = 0;
};

/// Writes the bank; `progress(done, total)` is called (from one thread at a time) as
/// recordings are finished. Throws std::invalid_argument for bad options and
/// std::runtime_error if writing fails; nothing is then left behind.
BankSummary write_bank(const BankOptions& options,
                       const std::function<void(int, int)>& progress = {});

/// The name of a recording: <subject>_<motion>_<take> (the class, or the motion of none).
std::string recording_name(const std::string& subject, Gesture gesture, int take);

}  // namespace irl::gesture::synth
