// The teacher split (feedback/teacher_split.h): one speaker per replicate, its first
// takes of every class train and its other takes are the advice; nobody else's
// recordings are kept.
#include <map>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "feedback/teacher_split.h"
#include "test_support.h"
#include "util/errors.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kClasses{"go_left", "go_right", "grasp"};

/// `speakers` speakers, `takes` takes of each class, each take in `variants` recordings
/// (the speech bank's noise variants share a take). Takes are numbered from 10 up in
/// steps of 3, listed in descending order, so that "the lowest take numbers" means
/// something other than "the first rows"; the manifest's own split is half and half.
Bank bank(int speakers, int takes, int variants = 3) {
  Bank b;
  b.manifest = "bank/manifest.csv";
  b.classes = kClasses;
  b.annotation_names = {"row"};
  for (int s = 0; s < speakers; ++s)
    for (int c = 0; c < static_cast<int>(kClasses.size()); ++c)
      for (int t = takes - 1; t >= 0; --t)
        for (int v = 0; v < variants; ++v) {
          const int take = 10 + 3 * t;
          const std::string speaker = "s" + std::to_string(s);
          b.recordings.push_back({fmt::format("{}_{}_{}_{}.wav", speaker, kClasses[c], take, v), c,
                                  speaker, take, s % 2 == 1});
          b.annotations.push_back({std::to_string(b.recordings.size() - 1)});
        }
  return b;
}

TEST(TeacherSplit, KeepsOnlyTheTeachersTakesTrainOnTheLowestAndTestOnTheOthers) {
  const Bank all = bank(5, 6);
  Bank b = all;
  split_by_teacher(b, "s3", 4, "remedy");
  ASSERT_EQ(b.recordings.size(), b.annotations.size());
  std::map<int, std::set<int>> train_takes, test_takes;
  std::map<int, int> train_count, test_count;
  for (std::size_t i = 0; i < b.recordings.size(); ++i) {
    const Recording& r = b.recordings[i];
    EXPECT_EQ(r.speaker, "s3") << r.file;  // nobody else's recording, train or test
    // The annotations follow their recordings.
    const auto original = static_cast<std::size_t>(std::stoi(b.annotations[i][0]));
    EXPECT_EQ(all.recordings[original].file, r.file);
    (r.test ? test_takes : train_takes)[r.label].insert(r.take);
    ++(r.test ? test_count : train_count)[r.label];
  }
  for (int c = 0; c < 3; ++c) {
    SCOPED_TRACE(kClasses[static_cast<std::size_t>(c)]);
    EXPECT_EQ(train_takes[c], (std::set<int>{10, 13, 16, 19}));  // the 4 lowest take numbers
    EXPECT_EQ(test_takes[c], (std::set<int>{22, 25}));
    EXPECT_EQ(train_count[c], 4 * 3);  // a take's variants stay together
    EXPECT_EQ(test_count[c], 2 * 3);
    for (int take : test_takes[c]) EXPECT_EQ(train_takes[c].count(take), 0u) << take;
  }
  EXPECT_EQ(b.manifest, all.manifest);
  EXPECT_EQ(b.classes, all.classes);
}

TEST(TeacherSplit, ATeacherWithTooFewTakesOfAClassIsRefusedNamingBankTeacherAndClass) {
  Bank b = bank(3, 5);
  // s1 loses its take 22 of grasp (class 2): 4 takes left, as many as train.
  std::erase_if(b.recordings, [](const Recording& r) {
    return r.speaker == "s1" && r.label == 2 && r.take == 22;
  });
  b.annotations.resize(b.recordings.size());
  Bank ok = b;
  EXPECT_NO_THROW(split_by_teacher(ok, "s0", 4, "remedy"));  // s0 has 5 of every class
  try {
    split_by_teacher(b, "s1", 4, "make a bank with more takes: tools/make_speech_bank --takes 8");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bank/manifest.csv: feedback.split teacher: teacher 's1' has too few takes "
                     "of class grasp (4 takes)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("needs at least 5 takes of every class"), std::string::npos) << m;
    EXPECT_NE(m.find("tools/make_speech_bank --takes 8"), std::string::npos) << m;
    EXPECT_EQ(m.find("go_left"), std::string::npos) << m;  // only the class short of takes
  }
  EXPECT_THROW(split_by_teacher(b, "nobody", 4, ""), InputError);
}

TEST(TeacherSplit, EachReplicateHasAnotherTeacherSharedForTheSameSeed) {
  const Bank b = bank(5, 6);
  std::set<std::string> first_round;
  for (int r = 1; r <= 5; ++r) {
    const std::string t = teacher_of(b, 2018, r);
    EXPECT_EQ(t, teacher_of(b, 2018, r));  // every condition of a replicate draws the same
    first_round.insert(t);
  }
  EXPECT_EQ(first_round.size(), 5u);  // replicates 1..5 of a 5-speaker bank: 5 teachers
  EXPECT_EQ(teacher_of(b, 2018, 0), teacher_of(b, 2018, 1));  // a run of one replicate
  std::set<std::string> second_round;
  for (int r = 6; r <= 10; ++r) second_round.insert(teacher_of(b, 2018, r));
  EXPECT_EQ(second_round.size(), 5u);  // a new order, every speaker once again
  std::string order_2018, order_2019, order_2018_again;
  for (int r = 1; r <= 10; ++r) {
    order_2018 += teacher_of(b, 2018, r);
    order_2019 += teacher_of(b, 2019, r);
    order_2018_again += teacher_of(bank(5, 6), 2018, r);
  }
  EXPECT_NE(order_2018, order_2019);  // another experiment seed, another order
  EXPECT_EQ(order_2018, order_2018_again);
  Bank one = bank(1, 6);
  EXPECT_EQ(teacher_of(one, 2018, 3), "s0");
}

TEST(TeacherSplit, TheOrderDependsOnTheBanksContentNotItsFolder) {
  // split_seed reads the manifest's content: two copies of a bank draw the same teachers.
  auto write = [](const fs::path& dir) {
    std::string manifest = "path,class,speaker,take,split\n";
    for (int s = 0; s < 6; ++s) {
      const std::string file = "s" + std::to_string(s) + ".wav";
      test::write_file(dir / file, file);
      manifest += file + ",go_left,s" + std::to_string(s) + ",0,train\n";
    }
    test::write_file(dir / "manifest.csv", manifest);
    return read_bank(dir / "manifest.csv", kClasses);
  };
  const Bank here = write(test::temp_dir("teacher_here"));
  const Bank there = write(test::temp_dir("teacher_there"));
  for (int r = 1; r <= 6; ++r) EXPECT_EQ(teacher_of(here, 7, r), teacher_of(there, 7, r));
}

}  // namespace
}  // namespace irl
