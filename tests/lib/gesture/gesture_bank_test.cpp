// The gesture bank writer and its command line: the manifest the host reads, train and
// test subjects apart, recordings independent of what else is generated, depth
// recordings on request, and bad arguments refused without writing anything.
#include <sys/wait.h>

#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bank.h"
#include "depth.h"
#include "feedback/recording_bank.h"
#include "skeleton.h"
#include "small_bank.h"
#include "test_support.h"

namespace irl::gesture::synth {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<std::string> class_names() { return {kGestureNames.begin(), kGestureNames.end()}; }

BankOptions small(const fs::path& out) { return small_bank(out); }

TEST(GestureBank, ManifestKeepsTrainAndTestSubjectsApart) {
  const auto dir = test::temp_dir("bank");
  const BankSummary summary = write_bank(small(dir / "b"));
  EXPECT_EQ(summary.recordings, 3 * 7 * 2);
  EXPECT_EQ(summary.test_recordings, 2 * 7 * 2);
  const Bank bank = read_bank(dir / "b" / "manifest.csv", class_names());
  ASSERT_EQ(bank.recordings.size(), 42u);
  std::set<std::string> train, test;
  std::vector<int> per_class(kGestures);
  for (const Recording& r : bank.recordings) {
    (r.test ? test : train).insert(r.speaker);
    if (!r.test) ++per_class[r.label];
    EXPECT_NO_THROW(read_skeleton_csv(r.file)) << r.file;
  }
  EXPECT_EQ(train, (std::set<std::string>{"s00"}));
  EXPECT_EQ(test, (std::set<std::string>{"s01", "s02"}));
  for (int n : per_class) EXPECT_EQ(n, 2);
  EXPECT_EQ(bank.annotation_names.front(), "handedness");
  EXPECT_FALSE(fs::exists(dir / "b" / "depth"));
  // Nothing but the bank is left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// Motion of none: each chosen motion `none_takes` times per subject, class none in the
// manifest (read as kNoLabel), named by the motion, listed in bank.yaml; the advice
// recordings are the same bytes as a bank made without them.
TEST(GestureBank, MotionOfNoneIsClassNoneInTheManifest) {
  const auto dir = test::temp_dir("bank");
  BankOptions o = small(dir / "none");
  o.none_takes = 2;
  const BankSummary summary = write_bank(o);
  EXPECT_EQ(summary.recordings, 3 * 7 * 2 + 3 * 4 * 2);
  const Bank bank = read_bank(dir / "none" / "manifest.csv", class_names());
  std::map<std::string, int> none_by_motion;
  for (const Recording& r : bank.recordings)
    if (r.label == kNoLabel) {
      const std::string name = r.file.stem().string();  // s01_talk_1
      ++none_by_motion[name.substr(name.find('_') + 1, name.rfind('_') - name.find('_') - 1)];
      EXPECT_NO_THROW(read_skeleton_csv(r.file)) << r.file;
    }
  EXPECT_EQ(none_by_motion, (std::map<std::string, int>{{"cross", 6}, {"idle", 6}, {"scratch", 6},
                                                        {"talk", 6}}));
  EXPECT_THAT(test::read_file(dir / "none" / "bank.yaml"),
              HasSubstr("none_takes: 2\nnone_motions: [idle, talk, scratch, cross]\n"));
  write_bank(small(dir / "plain"));
  EXPECT_EQ(test::read_file(dir / "none" / "skeleton" / "s01_wipe_1.csv"),
            test::read_file(dir / "plain" / "skeleton" / "s01_wipe_1.csv"));
  BankOptions bad = small(dir / "bad");
  bad.none_takes = 1;
  bad.none_motions = {Gesture::wipe};
  EXPECT_THROW(write_bank(bad), std::invalid_argument);
}

TEST(GestureBank, ARecordingDoesNotDependOnWhatElseIsGenerated) {
  const auto dir = test::temp_dir("bank");
  BankOptions all = small(dir / "all");
  BankOptions one = small(dir / "one");
  one.classes = {Gesture::wipe};
  one.threads = 1;
  write_bank(all);
  write_bank(one);
  for (const char* name : {"s00_wipe_1.csv", "s02_wipe_0.csv"})
    EXPECT_EQ(test::read_file(dir / "all" / "skeleton" / name),
              test::read_file(dir / "one" / "skeleton" / name))
        << name;
  BankOptions reseeded = small(dir / "reseeded");
  reseeded.seed = 7;
  write_bank(reseeded);
  EXPECT_NE(test::read_file(dir / "all" / "skeleton" / "s00_wipe_1.csv"),
            test::read_file(dir / "reseeded" / "skeleton" / "s00_wipe_1.csv"));
}

TEST(GestureBank, RendersDepthRecordingsOnRequest) {
  const auto dir = test::temp_dir("bank");
  BankOptions o = small(dir / "b");
  o.subjects = 2;
  o.takes = 1;
  o.classes = {Gesture::abort};
  o.depth = true;
  write_bank(o);
  const auto rows = test::read_csv(dir / "b" / "manifest_depth.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][0], "depth/s00_abort_0");
  const Bank bank = read_bank(dir / "b" / "manifest_depth.csv", class_names());
  EXPECT_EQ(bank.recordings.size(), 2u);
  EXPECT_TRUE(bank.recordings[1].test);
  const SkeletonRecording skeleton = read_skeleton_csv(dir / "b" / "skeleton" / "s00_abort_0.csv");
  const DepthRecording depth = read_depth_recording(dir / "b" / rows[1][0]);
  EXPECT_EQ(depth.frames.size(), skeleton.frames.size());
  EXPECT_EQ(depth.frames[0].cols, 320);
  EXPECT_EQ(depth.intrinsics.fx, 285);
  // The subject stands 2 to 2.6 m away: the image centre column sees the body there.
  const cv::Mat& f = depth.frames[depth.frames.size() / 2];
  int body = 0;
  for (int v = 0; v < f.rows; ++v) {
    const int mm = f.at<std::uint16_t>(v, f.cols / 2);
    body += mm > 1800 && mm < 2900;
  }
  EXPECT_GT(body, 0);
}

TEST(GestureBank, ReplacesAnEarlierBankButNoOtherFolder) {
  const auto dir = test::temp_dir("bank");
  BankOptions o = small(dir / "b");
  o.classes = {Gesture::go_left};
  write_bank(o);
  test::write_file(dir / "b" / "stale.txt", "from an earlier run");
  o.classes = {Gesture::go_right};
  write_bank(o);
  EXPECT_FALSE(fs::exists(dir / "b" / "stale.txt"));
  EXPECT_TRUE(fs::exists(dir / "b" / "skeleton" / "s00_go_right_0.csv"));
  EXPECT_FALSE(fs::exists(dir / "b" / "skeleton" / "s00_go_left_0.csv"));

  // A folder of someone else's, even another bank (a speech bank has a manifest.csv too).
  test::write_file(dir / "mine" / "notes.txt", "not a bank");
  test::write_file(dir / "mine" / "manifest.csv", "path,class,speaker,take,split\n");
  o.out = dir / "mine";
  EXPECT_THROW(write_bank(o), std::invalid_argument);
  EXPECT_EQ(test::read_file(dir / "mine" / "notes.txt"), "not a bank");
}

TEST(GestureBank, ChecksItsOptions) {
  const auto dir = test::temp_dir("bank");
  BankOptions o = small(dir / "b");
  o.train_subjects = 3;
  o.takes = 0;
  const auto problems = check_bank_options(o);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_THAT(problems[0], HasSubstr("--train-subjects 3"));
  EXPECT_THAT(problems[1], HasSubstr("--takes 0"));
  EXPECT_THROW(write_bank(o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "b"));
}

/// The command-line tool, built beside the irl executable.
struct Cli {
  int status = -1;
  std::string err;
};
Cli run_cli(const std::string& args, const fs::path& cwd) {
  const fs::path exe = fs::path(IRL_EXE).parent_path() / "irl_make_gesture_bank";
  const std::string command =
      "cd '" + cwd.string() + "' && '" + exe.string() + "' " + args + " > out.txt 2> err.txt";
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, test::read_file(cwd / "err.txt")};
}

TEST(GestureBankCli, RefusesBadArgumentsWithStatusTwoAndWritesNothing) {
  if (!fs::exists(fs::path(IRL_EXE).parent_path() / "irl_make_gesture_bank"))
    GTEST_SKIP() << "irl_make_gesture_bank not built";
  const auto dir = test::temp_dir("cli");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--subjects 0", "--subjects 0 is not in [1, 100]"},
      {"--subjects 3 --train-subjects 3", "leaving at least one test subject"},
      {"--takes x", "--takes: 'x' is not a non-negative integer"},
      {"--classes go_left,go_lft", "'go_lft' is no advice class"},
      {"--classes go_left,go_left", "'go_left' twice"},
      {"--threads 0", "--threads 0"},
      {"--seed", "--seed needs a value"},
      {"--depth=yes", "--depth takes no value"},
      {"--frobnicate", "unknown argument '--frobnicate'"},
      {"--difficulty hardest", "--difficulty 'hardest' is no level; the levels are: clean, "
                               "default, realistic, hard, mixed"},
      {"--difficulty", "--difficulty needs a value"},
      {"--difficulty=", "--difficulty '' is no level"},
  };
  for (const auto& [args, message] : cases) {
    const Cli run = run_cli(args + " --out bank", dir);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_THAT(run.err, HasSubstr(message)) << args;
    EXPECT_FALSE(fs::exists(dir / "bank")) << args;
  }
  const Cli run =
      run_cli("--out=bank --subjects 2 --train-subjects=1 --takes 1 --classes place", dir);
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(test::read_csv(dir / "bank" / "manifest.csv").size(), 3u);
}

}  // namespace
}  // namespace irl::gesture::synth
