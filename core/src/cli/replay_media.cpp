// Turns a recorded episode into frames: the environment's view draws each step's
// scene as a motion between the recorded states, cli/frames.h the captions.
#include "cli/replay_media.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "results/results.h"
#include "cli/frames.h"
#include "util/text_file.h"

namespace irl::cli {

namespace fs = std::filesystem;

namespace {

Verdict end_verdict(const ReplayEpisode& e) {
  if (e.record.failure) return Verdict::failed;
  if (e.record.success) return Verdict::final;
  return Verdict::truncated;
}

const char* verdict_words(Verdict v) {
  return v == Verdict::failed  ? "failed"
         : v == Verdict::final ? "task done"
                               : "cut off at max_steps";
}

/// The MJPG AVI always; the MP4 with the first codec this OpenCV's FFmpeg can open.
class VideoOut {
 public:
  VideoOut(const fs::path& dir, int fps, ReplayFiles& files) : files_(files) {
    const cv::Size size(kFrameWidth, kFrameHeight);
    const fs::path avi = dir / "replay.avi";
    if (!avi_.open(avi.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size))
      throw std::runtime_error("cannot open an MJPG video writer for " + avi.string());
    files_.names.push_back("replay.avi");
    // H.264 plays in browsers; MPEG-4 part 2 is the fallback FFmpeg always has.
    for (const char* codec : {"avc1", "mp4v"}) {
      if (mp4_.open((dir / "replay.mp4").string(),
                    cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]), fps, size)) {
        files_.mp4_codec = codec;
        files_.names.push_back("replay.mp4");
        break;
      }
    }
  }
  void write(const cv::Mat& frame, int times = 1) {
    for (int i = 0; i < times; ++i) {
      avi_.write(frame);
      if (mp4_.isOpened()) mp4_.write(frame);
      ++files_.frames;
    }
  }
  void close() {
    avi_.release();
    mp4_.release();
  }

 private:
  ReplayFiles& files_;
  cv::VideoWriter avi_, mp4_;
};

/// One row per executed step: what the agent did, with the state in words.
std::string trajectory_csv(const ReplayEpisode& e) {
  const Environment& env = *e.environment;
  std::string csv = "step,state,action,advice_offered,advised,bypasses,reward,return,next_state\n";
  double ret = 0;
  for (std::size_t k = 0; k < e.steps.size(); ++k) {
    const StepRecord& s = e.steps[k];
    ret += s.reward;
    fmt::format_to(std::back_inserter(csv), "{},{},{},{},{},{},{},{},{}\n", k + 1,
                   env.describe(s.state), env.action_name(s.action), int(s.advice_offered),
                   int(s.advised), s.bypasses, s.reward, ret,
                   s.next == kFailedState ? "failed" : env.describe(s.next));
  }
  return csv;
}

/// The key frames in rows of kStripColumns under a heading.
cv::Mat strip_of(const std::vector<cv::Mat>& tiles, const std::string& heading, Verdict verdict) {
  const int n = static_cast<int>(tiles.size());
  const int columns = std::min(n, kStripColumns);
  const int rows = (n + columns - 1) / columns;
  cv::Mat strip(kStripHeadingHeight + rows * kTileHeight, columns * kTileWidth, CV_8UC3,
                cv::Scalar(236, 236, 236));
  draw_heading(strip.cols, kStripHeadingHeight, heading, verdict)
      .copyTo(strip(cv::Rect(0, 0, strip.cols, kStripHeadingHeight)));
  for (int i = 0; i < n; ++i)
    tiles[static_cast<std::size_t>(i)].copyTo(strip(
        cv::Rect((i % columns) * kTileWidth, kStripHeadingHeight + (i / columns) * kTileHeight,
                 kTileWidth, kTileHeight)));
  return strip;
}

}  // namespace

ReplayFiles write_replay(const ReplayEpisode& e, const fs::path& dir, int fps) {
  const Environment& env = *e.environment;
  const View& view = *e.view;
  const int n = static_cast<int>(e.steps.size());
  auto title = [&](int step) {
    return fmt::format("{} | {} | agent {} | episode {} of {} | step {} of {}", e.experiment,
                       e.point, e.agent, e.episode, e.episodes, step, n);
  };
  ReplayFiles files;
  VideoOut video(dir, fps, files);
  std::vector<cv::Mat> tiles;

  const int initial = e.steps.front().state;
  const Motion still{initial, initial, -1, 1, Verdict::none};
  CaptionText caption{title(0), "start", false, "", 0, "return +0.00", env.describe(initial)};
  video.write(draw_frame(view, still, caption), kStartFrames);
  tiles.push_back(draw_tile(view, still, "start", "return +0.00", false));

  const Verdict end = end_verdict(e);
  double ret = 0;
  cv::Mat last;
  for (int k = 0; k < n; ++k) {
    const StepRecord& s = e.steps[static_cast<std::size_t>(k)];
    const bool failed = s.next == kFailedState;
    ret += s.reward;
    Motion motion{s.state, s.next, s.action, 0, Verdict::none};
    const std::string name(env.action_name(s.action));
    caption = {title(k + 1),
               name,
               s.advised,
               // A run's record knows that advice came and was not taken, not why.
               s.advice_offered && !s.advised ? "advice not taken" : "",
               s.bypasses,
               fmt::format("reward {:+.2f}   return {:+.2f}", s.reward, ret),
               "next: " + (failed ? std::string("failed state") : env.describe(s.next))};
    for (int i = 1; i <= kMotionFrames; ++i) {
      motion.t = static_cast<double>(i) / kMotionFrames;
      video.write(draw_frame(view, motion, caption));
    }
    // Only the last step's state is marked: the episode ends there.
    const Verdict verdict = k + 1 == n ? end : Verdict::none;
    motion.verdict = verdict;
    video.write(draw_frame(view, motion, caption), kHoldFrames);
    tiles.push_back(
        draw_tile(view, motion, fmt::format("{}. {}", k + 1, name),
                  fmt::format("r {:+.2f}  return {:+.2f}{}", s.reward, ret,
                              s.bypasses > 0 ? fmt::format("  bypassed {}", s.bypasses) : ""),
                  s.advised));
    if (k + 1 == n) {
      caption.detail =
          fmt::format("episode over: {} steps, return {:+.2f}, {}", n, ret, verdict_words(end));
      last = draw_frame(view, motion, caption);
    }
  }
  video.write(last, kEndFrames);
  video.close();

  const std::string heading = fmt::format(
      "{} | {} | agent {} | episode {} of {}: {} steps, return {:+.2f}, {}", e.experiment, e.point,
      e.agent, e.episode, e.episodes, n, ret, verdict_words(end));
  const cv::Mat strip = strip_of(tiles, heading, end);
  const fs::path png = dir / "replay_strip.png";
  if (!cv::imwrite(png.string(), strip)) throw std::runtime_error("cannot write " + png.string());
  files.names.push_back("replay_strip.png");
  files.strip_width = strip.cols;
  files.strip_height = strip.rows;
  write_text(dir / "trajectory.csv", trajectory_csv(e));
  files.names.push_back("trajectory.csv");
  return files;
}

void rename_into_place(const fs::path& tmp, const fs::path& dir) {
  const fs::path old =
      dir.parent_path() / fmt::format(".old.{}.{}", dir.filename().string(), temp_suffix());
  if (fs::exists(dir)) fs::rename(dir, old);
  fs::rename(tmp, dir);
  fs::remove_all(old);
}

}  // namespace irl::cli
