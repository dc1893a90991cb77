// irl replay end to end: the replayed episode is the one irl run recorded for that
// agent (return and steps), the video opens with the expected number of frames, the
// strip has the expected size, and bad arguments exit with status 2, writing nothing.
#include <gtest/gtest.h>

#include <algorithm>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSmall = {"run.episodes=30", "run.agents=2"};

std::vector<std::string> replay_args(std::vector<std::string> extra) {
  std::vector<std::string> args = {"replay",
                                   test::source_path("experiments/rl_vs_irl.yaml").string()};
  args.insert(args.end(), kSmall.begin(), kSmall.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// Frames a video holds, counted by reading them; -1 if it does not open.
int frames_in(const fs::path& video, cv::Size& size) {
  cv::VideoCapture capture(video.string());
  if (!capture.isOpened()) return -1;
  int n = 0;
  for (cv::Mat frame; capture.read(frame); ++n) size = frame.size();
  return n;
}

// The timing and sizes of core/src/cli/replay_media.h and frames.h.
int expected_frames(int steps) { return 8 + steps * (10 + 4) + 16; }
cv::Size expected_strip(int steps) {
  const int tiles = steps + 1, columns = std::min(tiles, 6);
  return {columns * 320, 44 + (tiles + columns - 1) / columns * 234};
}

fs::path episode_dir(int agent, int episode) {
  return "agent" + std::to_string(agent) + "_episode" + std::to_string(episode);
}

struct Replayed {
  int steps = 0;
  double ret = 0;
};

/// Replays `agent`'s `episode` of point irl into `out` and checks its files.
Replayed replay_and_check(const fs::path& out, int agent, int episode) {
  const auto run =
      test::run_irl(replay_args({"--point", "irl", "--agent", std::to_string(agent), "--episode",
                                 std::to_string(episode), "--out", out.string()}));
  EXPECT_EQ(run.status, 0) << run.err;
  const auto rows = test::read_csv(out / "trajectory.csv");
  Replayed r;
  r.steps = static_cast<int>(rows.size()) - 1;
  EXPECT_GE(r.steps, 1);
  if (r.steps < 1) return r;
  r.ret = test::csv_column(out / "trajectory.csv", "return").back();

  cv::Size size;
  EXPECT_EQ(frames_in(out / "replay.avi", size), expected_frames(r.steps));
  EXPECT_EQ(size, cv::Size(800, 560));
  if (fs::exists(out / "replay.mp4")) {
    EXPECT_EQ(frames_in(out / "replay.mp4", size), expected_frames(r.steps));
  }
  const cv::Mat strip = cv::imread((out / "replay_strip.png").string());
  EXPECT_FALSE(strip.empty());
  EXPECT_EQ(strip.size(), expected_strip(r.steps));
  EXPECT_NE(run.out.find(std::to_string(expected_frames(r.steps)) + " frames"), std::string::npos)
      << run.out;
  // Nothing is left beside the folder but the folder.
  for (const auto& item : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(item.path().filename().string().rfind(".tmp.", 0), std::string::npos);
  return r;
}

TEST(Replay, EpisodeEqualsWhatTheRunRecordedAndTheVideoOpens) {
  const fs::path root = test::temp_dir("replay");
  std::vector<std::string> run_args = {"run",
                                       test::source_path("experiments/rl_vs_irl.yaml").string(),
                                       "--results", (root / "results").string(), "--quiet"};
  run_args.insert(run_args.end(), kSmall.begin(), kSmall.end());
  const auto run = test::run_irl(run_args);
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path point = root / "results" / "rl_vs_irl" / "irl";
  const auto returns = test::read_csv(point / "returns.csv");
  const auto steps = test::csv_column(point / "curve.csv", "steps");
  ASSERT_EQ(returns.size(), 3u);

  for (const int episode : {30, 7}) {
    const Replayed a0 = replay_and_check(root / episode_dir(0, episode), 0, episode);
    const Replayed a1 = replay_and_check(root / episode_dir(1, episode), 1, episode);
    // returns.csv: one row per agent, the agent first, then one column per episode.
    EXPECT_DOUBLE_EQ(a0.ret, std::stod(returns[1][static_cast<std::size_t>(episode)]));
    EXPECT_DOUBLE_EQ(a1.ret, std::stod(returns[2][static_cast<std::size_t>(episode)]));
    // curve.csv's steps are the mean over the two agents.
    EXPECT_DOUBLE_EQ((a0.steps + a1.steps) / 2.0, steps[static_cast<std::size_t>(episode - 1)]);
  }
}

TEST(Replay, DefaultsToTheFirstPointAgentZeroAndTheLastEpisode) {
  const fs::path cwd = test::temp_dir("replay-default");
  const auto run = test::run_irl(replay_args({}), cwd);
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path dir = cwd / "results" / "rl_vs_irl" / "replay" / "rl" / "agent0_episode30";
  for (const char* file : {"replay.avi", "replay_strip.png", "trajectory.csv"})
    EXPECT_TRUE(fs::is_regular_file(dir / file)) << file;
  // Replaying again replaces the folder.
  EXPECT_EQ(test::run_irl(replay_args({}), cwd).status, 0);
  EXPECT_TRUE(fs::is_regular_file(dir / "trajectory.csv"));
}

TEST(Replay, BadArgumentsExitTwoAndWriteNothing) {
  const fs::path cwd = test::temp_dir("replay-bad");
  test::write_file(cwd / "a_file", "not a folder\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--point", "irll"}, "its points: rl, irl"},
      {{"--agent", "2"}, "--agent"},
      {{"--agent", "-1"}, "--agent"},
      {{"--episode", "0"}, "--episode"},
      {{"--episode", "31"}, "--episode"},
      {{"--fps", "0"}, "--fps"},
      {{"--out", (cwd / "a_file" / "replay").string()}, "--out"},
      {{"--out", (cwd / "a_file").string()}, "not a replay folder"},
      {{"--frames", "3"}, "unknown option"},
      {{"learner.alpha=7"}, "learner.alpha"},
  };
  for (const auto& [extra, message] : cases) {
    const auto run = test::run_irl(replay_args(extra), cwd);
    EXPECT_EQ(run.status, 2) << extra.front() << ": " << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
  }
  // An environment without a view (a plugin the tests alone build) is refused by name.
  test::write_file(cwd / "corridor.yaml",
                   "name: corridor\nseed: 1\nrun: {agents: 1, episodes: 3, max_steps: 20}\n"
                   "environment: {plugin: corridor}\nlearner: {plugin: sarsa}\n"
                   "feedback: {probability: 0.0}\naffordance: {plugin: none}\n");
  const auto viewless = test::run_irl(
      {"replay", (cwd / "corridor.yaml").string(), "--plugin-path", IRL_TEST_PLUGIN_DIR}, cwd);
  EXPECT_EQ(viewless.status, 2) << viewless.err;
  EXPECT_NE(viewless.err.find("environment 'corridor' has none"), std::string::npos)
      << viewless.err;
  std::vector<std::string> left;
  for (const auto& item : fs::directory_iterator(cwd)) left.push_back(item.path().filename());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"a_file", "corridor.yaml"}));
}

// The grid worlds are drawn by their own views (windy gridworld, and cliff walking with
// the cliff a failed state): the wind, the cliff and the agent; short episodes, cut off.
TEST(Replay, TheGridWorldsAreDrawnByTheirViews) {
  const fs::path cwd = test::temp_dir("replay-grid");
  for (const std::string point : {"windy_sarsa", "cliff_fails_rl"}) {
    const fs::path out = cwd / point;
    const auto run = test::run_irl(
        {"replay", test::source_path("experiments/textbook.yaml").string(), "run.agents=1",
         "run.episodes=5", "run.max_steps=12", "--point", point, "--out", out.string()},
        cwd);
    ASSERT_EQ(run.status, 0) << point << ": " << run.err;
    const int steps = static_cast<int>(test::read_csv(out / "trajectory.csv").size()) - 1;
    cv::Size size;
    EXPECT_EQ(frames_in(out / "replay.avi", size), expected_frames(steps)) << point;
    const cv::Mat strip = cv::imread((out / "replay_strip.png").string());
    EXPECT_EQ(strip.size(), expected_strip(steps)) << point;
  }
}

}  // namespace
}  // namespace irl
