// `feedback.split: teacher` in a real `irl run`: every replicate has a teacher of its
// own, shared by every condition of the replicate, its recogniser trained on the
// teacher's first takes and the advice drawn from its other takes only; the points'
// metadata.yaml says so, and each teacher's recogniser is trained and cached apart.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <set>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

TEST(TeacherSplitRun, EachReplicateAdvisesWithItsTeachersOtherTakesOnly) {
  const fs::path cwd = test::temp_dir("teacher-split-run");
  // 2 subjects x 7 classes x 3 takes; the manifest's own split (1 train subject) would
  // give 21 test recordings, the teacher split 7 (3 takes, 2 of them train).
  const fs::path tool = fs::path(IRL_EXE).parent_path() / "irl_make_gesture_bank";
  const std::string command = tool.string() + " --out " + (cwd / "bank").string() +
                              " --subjects 2 --train-subjects 1 --takes 3 > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  test::write_file(cwd / "teacher.yaml",
                   "name: teacher\n"
                   "include: [configs/cleaning_table.yaml, configs/learners/sarsa.yaml]\n"
                   "run: {agents: 2, episodes: 3, replicates: 2}\n"
                   "feedback:\n"
                   "  probability: 0.3\n"
                   "  delivery: recorded\n"
                   "  split: teacher\n"
                   "  train_per_class: 2\n"
                   "  integration: {plugin: unimodal, modality: gestures}\n"
                   "  modalities:\n"
                   "    gestures: {recognizer: {plugin: gesture_gwr, model_dir: ''}, bank: "
                   "bank/manifest.csv}\n"
                   "conditions:\n"
                   "  low: {feedback.theta_min: 0.0}\n"
                   "  high: {feedback.theta_min: 0.5}\n");
  const auto run = test::run_irl({"run", "teacher.yaml", "--quiet", "--results", "results"}, cwd);
  ASSERT_EQ(run.status, 0) << run.err;

  std::set<std::string> teachers;
  for (int r = 1; r <= 2; ++r) {
    SCOPED_TRACE("replicate " + std::to_string(r));
    std::string teacher;
    double accuracy = -1;
    for (const char* condition : {"low", "high"}) {
      const fs::path meta = cwd / "results" / "teacher" /
                            (std::string(condition) + "+replicate=" + std::to_string(r)) /
                            "metadata.yaml";
      ASSERT_TRUE(fs::exists(meta)) << meta;
      const YAML::Node feedback = YAML::LoadFile(meta.string())["feedback"];
      EXPECT_EQ(feedback["split"].as<std::string>(""), "teacher") << test::read_file(meta);
      EXPECT_EQ(feedback["train_per_class"].as<int>(0), 2);
      const YAML::Node m = feedback["modalities"][0];
      ASSERT_TRUE(m.IsMap()) << test::read_file(meta);
      EXPECT_EQ(m["test_recordings"].as<int>(), 7);  // 1 take of each class, the teacher's
      EXPECT_EQ(m["train_recordings"].as<int>(), 14);
      // Both conditions of a replicate have its teacher and so its recogniser.
      if (teacher.empty()) {
        teacher = m["teacher"].as<std::string>();
        accuracy = m["accuracy"].as<double>();
      } else {
        EXPECT_EQ(m["teacher"].as<std::string>(), teacher);
        EXPECT_EQ(m["accuracy"].as<double>(), accuracy);
      }
    }
    teachers.insert(teacher);
  }
  // Two replicates of a two-subject bank: each subject teaches once.
  EXPECT_EQ(teachers, (std::set<std::string>{"s00", "s01"}));

  // Each teacher's recogniser trained on its own takes, so its predictions are cached
  // apart: the two replicates' banks have the same shape (21 recordings, 14 train), and
  // a memo keyed on the shape alone would have answered the second from the first.
  int caches = 0;
  for (const auto& e : fs::directory_iterator(cwd / "cache" / "predictions"))
    caches += e.path().filename().string().rfind("gesture_gwr-", 0) == 0;
  EXPECT_EQ(caches, 2);
}

}  // namespace
}  // namespace irl
