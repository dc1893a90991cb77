// The files of irl replay: one recorded episode as a video (every step drawn by the
// environment's view as a motion, with frames in between), a strip of key frames (the
// state at the start and after each step) and the trajectory as CSV.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "run/interactive_loop.h"
#include "irl/environment.h"
#include "irl/view.h"
#include "cli/args.h"

namespace irl::cli {

/// One agent's episode as recorded while it trained.
struct ReplayEpisode {
  std::string experiment, point;
  int agent = 0;
  int episode = 1;  ///< 1-based, as in returns.csv
  int episodes = 1;
  int max_steps = 100;
  const Environment* environment = nullptr;
  const View* view = nullptr;  ///< the environment's view (cli/frames.h: view_of)
  EpisodeRecord record;
  std::vector<StepRecord> steps;
};

/// The video's timing in frames: the start held, each step as a motion then held,
/// the end held.
inline constexpr int kStartFrames = 8;
inline constexpr int kMotionFrames = 10;
inline constexpr int kHoldFrames = 4;
inline constexpr int kEndFrames = 16;
/// Key frames per row of the strip.
inline constexpr int kStripColumns = 6;
inline constexpr int kStripHeadingHeight = 44;

/// Frames of the video of an episode of `steps` steps.
constexpr int replay_frame_count(int steps) {
  return kStartFrames + steps * (kMotionFrames + kHoldFrames) + kEndFrames;
}

/// What was written.
struct ReplayFiles {
  std::vector<std::string> names;  ///< file names inside the folder
  int frames = 0;
  std::string mp4_codec;  ///< the fourcc replay.mp4 was written with ("" if none opened)
  int strip_width = 0, strip_height = 0;
};

/// Writes replay.avi (MJPG), replay.mp4 (H.264 if the encoder is there, else MPEG-4
/// part 2, else none), replay_strip.png and trajectory.csv into `dir`.
ReplayFiles write_replay(const ReplayEpisode& episode, const std::filesystem::path& dir, int fps);

/// Moves `tmp` into place as `dir`, replacing an older replay; a killed replay leaves
/// either the old folder or the new one, plus at worst a dot-folder beside them.
void rename_into_place(const std::filesystem::path& tmp, const std::filesystem::path& dir);

/// irl replay --session DIR: draws an episode of a live session from its log.
int replay_session(const Args& args);

}  // namespace irl::cli
