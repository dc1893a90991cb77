// The gesture bank's difficulty levels (difficulty.h): default is the bank made without
// the option, byte for byte; the knobs do what they say, measured on the recordings a
// bank holds (tracker jitter, untracked share, spread between people); a mixed bank
// names each recording's level for irl recognizer eval --by difficulty.
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bank.h"
#include "feedback/recording_bank.h"
#include "skeleton.h"
#include "small_bank.h"
#include "sloppy_strokes.h"
#include "test_support.h"

namespace irl::gesture::synth {
namespace {

namespace fs = std::filesystem;

/// Four subjects, so that a mixed bank's test split holds every level.
BankOptions small(const fs::path& out, const std::string& difficulty) {
  return small_bank(out, difficulty, 4);
}

/// What the tracker did to a bank's recordings, measured from its CSVs alone.
struct Measured {
  double torso_jitter = 0;    ///< RMS second difference of the torso joint, m
  double untracked = 0;       ///< share of joint samples with confidence 0
  double hand_untracked = 0;  ///< that share among the two hands' samples
};

Measured measure(const fs::path& folder) {
  std::vector<std::string> classes(kGestureNames.begin(), kGestureNames.end());
  const Bank bank = read_bank(folder / "manifest.csv", classes);
  double jitter = 0;
  long second_differences = 0, samples = 0, lost = 0, hand_samples = 0, hand_lost = 0;
  for (const Recording& r : bank.recordings) {
    const SkeletonRecording s = read_skeleton_csv(r.file);
    const int torso = static_cast<int>(Joint::torso);
    for (std::size_t i = 2; i < s.frames.size(); ++i) {
      const auto& a = s.frames[i - 2].joints[torso], &b = s.frames[i - 1].joints[torso],
                  &c = s.frames[i].joints[torso];
      if (!a.tracked() || !b.tracked() || !c.tracked()) continue;
      jitter += (a.position - 2 * b.position + c.position).squaredNorm();
      ++second_differences;
    }
    for (const SkeletonFrame& f : s.frames)
      for (int j = 0; j < kJoints; ++j) {
        const bool hand = j == static_cast<int>(Joint::left_hand) ||
                          j == static_cast<int>(Joint::right_hand);
        ++samples;
        hand_samples += hand;
        if (!f.joints[j].tracked()) {
          ++lost;
          hand_lost += hand;
        }
      }
  }
  return {std::sqrt(jitter / static_cast<double>(second_differences)),
          static_cast<double>(lost) / static_cast<double>(samples),
          static_cast<double>(hand_lost) / static_cast<double>(hand_samples)};
}

std::vector<std::string> column(const fs::path& manifest, const std::string& name) {
  const auto rows = test::read_csv(manifest);
  std::vector<std::string> values;
  std::size_t at = 0;
  while (at < rows.front().size() && rows.front()[at] != name) ++at;
  EXPECT_LT(at, rows.front().size()) << name;
  for (std::size_t r = 1; r < rows.size() && at < rows.front().size(); ++r)
    values.push_back(rows[r][at]);
  return values;
}

TEST(GestureDifficulty, DefaultIsTheBankMadeWithoutTheOption) {
  const auto dir = test::temp_dir("difficulty");
  BankOptions without = small(dir / "without", "default");
  without.difficulty = BankOptions{}.difficulty;
  write_bank(without);
  write_bank(small(dir / "default", "default"));
  for (const auto& entry : fs::recursive_directory_iterator(dir / "without")) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), dir / "without");
    EXPECT_EQ(test::read_file(entry.path()), test::read_file(dir / "default" / rel)) << rel;
  }
  // No level columns: the manifest (whose hash seeds the split) is as it always was.
  EXPECT_EQ(test::read_csv(dir / "default" / "manifest.csv").front().back(), "hand_lost_frames");
}

TEST(GestureDifficulty, HarderLevelsJitterAndLoseMoreAndSpreadPeopleWider) {
  const auto dir = test::temp_dir("difficulty");
  std::map<std::string, Measured> m;
  std::map<std::string, double> amplitude_spread;
  for (const char* level : {"clean", "default", "realistic", "hard"}) {
    write_bank(small(dir / level, level));
    m[level] = measure(dir / level);
    double lo = 10, hi = 0;
    for (const std::string& a : column(dir / level / "manifest.csv", "amplitude")) {
      lo = std::min(lo, std::stod(a));
      hi = std::max(hi, std::stod(a));
    }
    amplitude_spread[level] = hi - lo;
  }
  EXPECT_LT(m["clean"].torso_jitter, m["default"].torso_jitter);
  EXPECT_LT(m["default"].torso_jitter, m["realistic"].torso_jitter);
  EXPECT_LT(m["default"].torso_jitter, m["hard"].torso_jitter);
  EXPECT_EQ(m["clean"].untracked, 0);
  EXPECT_LT(m["default"].untracked, m["realistic"].untracked);
  EXPECT_LT(m["realistic"].untracked, m["hard"].untracked);
  EXPECT_LT(m["default"].hand_untracked, m["hard"].hand_untracked);
  // The same people, their amplitudes spread wider the harder the level.
  EXPECT_LT(amplitude_spread["clean"], amplitude_spread["default"]);
  EXPECT_LT(amplitude_spread["default"], amplitude_spread["hard"]);
  // Occlusions only where the level has them, and counted in the manifest.
  for (const std::string& n : column(dir / "clean" / "manifest.csv", "occluded_frames"))
    EXPECT_EQ(n, "0");
  int occluded = 0;
  for (const std::string& n : column(dir / "hard" / "manifest.csv", "occluded_frames"))
    occluded += std::stoi(n);
  EXPECT_GT(occluded, 0);
}

TEST(GestureDifficulty, AMixedBankNamesEachRecordingsLevel) {
  const auto dir = test::temp_dir("difficulty");
  write_bank(small(dir / "mixed", "mixed"));
  std::vector<std::string> classes(kGestureNames.begin(), kGestureNames.end());
  const Bank bank = read_bank(dir / "mixed" / "manifest.csv", classes);
  ASSERT_EQ(bank.annotation_names.back(), "difficulty");
  std::set<std::string> test_levels;
  for (std::size_t i = 0; i < bank.recordings.size(); ++i)
    if (bank.recordings[i].test) test_levels.insert(bank.annotations[i].back());
  EXPECT_EQ(test_levels, (std::set<std::string>{"clean", "default", "realistic", "hard"}));
  // A recording of a mixed bank is the recording of the bank at its own level.
  write_bank(small(dir / "hard", "hard"));
  const std::string name = "s01_wipe_1.csv";  // (1 + 1) mod 4: realistic
  write_bank(small(dir / "realistic", "realistic"));
  EXPECT_EQ(test::read_file(dir / "mixed" / "skeleton" / name),
            test::read_file(dir / "realistic" / "skeleton" / name));
  EXPECT_NE(test::read_file(dir / "hard" / "skeleton" / name),
            test::read_file(dir / "realistic" / "skeleton" / name));
}

TEST(GestureDifficulty, SloppyStrokesMissTheirTargetsAndHoldsFollow) {
  HandPath planned(Eigen::Vector3d::Zero());
  planned.to({0.3, 0, 0}, 0.5);
  planned.hold(0.2);
  planned.to({0.3, 0.3, 0}, 0.5);
  HandPath same = planned, sloppy = planned;
  Rng rng(5);
  make_sloppy(same, kDifficulties[0], rng);  // clean: untouched
  for (std::size_t i = 0; i < planned.strokes().size(); ++i)
    EXPECT_EQ(same.strokes()[i].target, planned.strokes()[i].target);
  make_sloppy(sloppy, *find_difficulty("hard"), rng);
  EXPECT_GT((sloppy.strokes()[0].target - planned.strokes()[0].target).norm(), 1e-4);
  EXPECT_EQ(sloppy.strokes()[1].target, sloppy.strokes()[0].target);  // the hold follows
  EXPECT_NEAR(sloppy.duration(), planned.duration(), 1e-12);
}

}  // namespace
}  // namespace irl::gesture::synth
