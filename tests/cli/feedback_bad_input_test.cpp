// Bad input to recorded feedback, as a user would make it: the feedback section, the
// bank manifest and the gesture recordings it names. Each case exits with status 2,
// names the file (and line) or key, and writes no results and no prediction cache.
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "test_support.h"
#include "tiny_gesture_bank.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

const fs::path& tiny_bank() { return test::tiny_gesture_bank(); }

std::string experiment(const std::string& feedback) {
  return "name: bad\n"
         "include: [configs/cleaning_table.yaml, configs/learners/sarsa.yaml]\n"
         "run: {agents: 2, episodes: 3}\n"
         "feedback:\n"
         "  probability: 0.3\n" +
         feedback;
}

const std::string kGestures =
    "  delivery: recorded\n"
    "  integration: {plugin: unimodal, modality: gestures}\n"
    "  modalities:\n"
    "    gestures: {recognizer: {plugin: gesture_gwr, model_dir: ''}, bank: bank/manifest.csv}\n";

/// Rewrites the manifest's rows through `edit` (header kept); a row returned empty is dropped.
void edit_manifest(const fs::path& bank,
                   const std::function<std::string(const std::string&)>& edit) {
  std::ifstream in(bank / "manifest.csv");
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  while (std::getline(in, line)) {
    const std::string e = edit(line);
    if (!e.empty()) out += e + "\n";
  }
  test::write_file(bank / "manifest.csv", out);
}

/// The first test recording of `cls` in the manifest (its path relative to the bank).
std::string first_test(const fs::path& bank, const std::string& cls) {
  std::ifstream in(bank / "manifest.csv");
  std::string line;
  while (std::getline(in, line))
    if (line.find("," + cls + ",") != std::string::npos && line.find(",test,") != std::string::npos)
      return line.substr(0, line.find(','));
  throw std::runtime_error("no test recording of " + cls);
}

struct Case {
  const char* name;
  std::string experiment;
  std::function<void(const fs::path& bank)> damage;  ///< applied to the bank's copy
  std::vector<std::string> expected;
};

std::string frames_csv(int frames, double hand_confidence, const char* y = "1.0") {
  const char* joints[] = {"head",       "neck",       "torso",          "left_shoulder",
                          "left_elbow", "left_hand",  "right_shoulder", "right_elbow",
                          "right_hand", "left_hip",   "left_knee",      "left_foot",
                          "right_hip",  "right_knee", "right_foot"};
  std::string s = "frame,joint,x,y,z,confidence\n";
  for (int f = 0; f < frames; ++f)
    for (const char* j : joints) {
      const bool hand = std::string(j).find("hand") != std::string::npos;
      const bool shoulder = std::string(j).find("shoulder") != std::string::npos;
      s += std::to_string(f) + "," + j + "," + (shoulder && j[0] == 'l' ? "0.19" : "-0.19") + "," +
           (hand ? y : "1.0") + ",2.3," + (hand ? std::to_string(hand_confidence) : "1") + "\n";
    }
  return s;
}

std::vector<Case> cases() {
  const auto none = [](const fs::path&) {};
  std::string speech_named = kGestures;
  speech_named.replace(speech_named.find("modality: gestures"), 18, "modality: speech");
  return {
      {"theta_min_above_one",
       experiment("  theta_min: 1.5\n" + kGestures),
       none,
       {"e.yaml:6:14: feedback.theta_min: expected real in [0, 1], got '1.5'"}},
      {"theta_min_negative",
       experiment("  theta_min: -0.25\n" + kGestures),
       none,
       {"e.yaml:6:14: feedback.theta_min: expected real in [0, 1], got '-0.25'"}},
      {"modality_without_recogniser",
       experiment(speech_named),
       none,
       {"e.yaml:7:45: feedback.integration 'unimodal': modality 'speech' has no recogniser (the "
        "experiment's feedback.modalities: gestures)"}},
      {"no_modalities",
       experiment("  delivery: recorded\n"),
       none,
       {"feedback.modalities: delivery 'recorded' needs at least one modality"}},
      {"modalities_not_a_mapping",
       experiment("  delivery: recorded\n  modalities: [speech, gestures]\n"),
       none,
       {"e.yaml:7:15: feedback.modalities: expected a mapping of modality names"}},
      {"modality_unknown_key",
       experiment("  delivery: recorded\n  modalities:\n    gestures: {recognizer: {plugin: "
                  "gesture_gwr}, bnak: bank/manifest.csv}\n"),
       none,
       {"feedback.modalities.gestures.bnak: unknown key; known: recognizer, bank"}},
      {"modality_without_bank",
       experiment("  delivery: recorded\n  modalities:\n    gestures: {recognizer: {plugin: "
                  "gesture_gwr}}\n"),
       none,
       {"feedback.modalities.gestures.bank: expected the path of a bank manifest"}},
      {"unknown_recogniser",
       experiment("  delivery: recorded\n  modalities:\n    gestures: {recognizer: {plugin: "
                  "gesture_gw}, bank: bank/manifest.csv}\n"),
       none,
       {"e.yaml:8:37: feedback.modalities.gestures.recognizer.plugin:", "gesture_gwr"}},
      {"unknown_integration",
       experiment("  delivery: recorded\n  integration: {plugin: cruz2019}\n  modalities:\n"
                  "    gestures: {recognizer: {plugin: gesture_gwr}, bank: bank/manifest.csv}\n"),
       none,
       {"e.yaml:7:25: feedback.integration.plugin:", "cruz2018"}},
      {"bank_missing",
       experiment("  delivery: recorded\n  modalities:\n    gestures: {recognizer: {plugin: "
                  "gesture_gwr}, bank: nowhere/manifest.csv}\n"),
       none,
       {"feedback.modalities.gestures.bank: no bank manifest at 'nowhere/manifest.csv'"}},
      {"teacher_bank_missing",
       experiment("  delivery: recorded\n  split: teacher\n  modalities:\n    gestures: "
                  "{recognizer: {plugin: gesture_gwr}, bank: nowhere/gestures_teacher/manifest.csv}\n"),
       none,
       {"e.yaml:9:57: feedback.modalities.gestures.bank: no bank manifest at "
        "'nowhere/gestures_teacher/manifest.csv' (make one with tools/make_gesture_bank --takes 8 "
        "--out nowhere/gestures_teacher, or name another)"}},
      {"bank_missing_a_class",
       experiment(kGestures),
       [](const fs::path& b) {
         edit_manifest(b, [](const std::string& row) {
           return row.find(",abort,") != std::string::npos &&
                          row.find(",test,") != std::string::npos
                      ? std::string()
                      : row;
         });
       },
       {"manifest.csv: the bank of modality 'gestures' has no test recordings of class abort"}},
      {"bank_without_training_of_a_class",
       experiment(kGestures),
       [](const fs::path& b) {
         edit_manifest(b, [](const std::string& row) {
           return row.find(",wipe,") != std::string::npos &&
                          row.find(",train,") != std::string::npos
                      ? std::string()
                      : row;
         });
       },
       {"no training recordings of class 5"}},
      {"manifest_unknown_class",
       experiment(kGestures),
       [](const fs::path& b) {
         bool done = false;
         edit_manifest(b, [&](const std::string& row) {
           if (done || row.find(",go_left,") == std::string::npos) return row;
           done = true;
           std::string r = row;
           r.replace(r.find(",go_left,"), 9, ",go_up,");
           return r;
         });
       },
       {"manifest.csv:2: class: 'go_up' is no advice class"}},
      {"recording_wrong_header",
       experiment(kGestures),
       [](const fs::path& b) { test::write_file(b / first_test(b, "grasp"), "frame,joint,x,y\n"); },
       {"_grasp_0.csv:1: header is 'frame,joint,x,y'"}},
      {"recording_one_frame",
       experiment(kGestures),
       [](const fs::path& b) { test::write_file(b / first_test(b, "place"), frames_csv(1, 1.0)); },
       {"_place_0.csv: 1 frame(s); a gesture needs at least 2"}},
      {"recording_nan",
       experiment(kGestures),
       [](const fs::path& b) {
         test::write_file(b / first_test(b, "wipe"), frames_csv(4, 1.0, "nan"));
       },
       {"_wipe_0.csv:7: y 'nan' is not a finite number"}},
      {"recording_no_tracked_hand",
       experiment(kGestures),
       [](const fs::path& b) { test::write_file(b / first_test(b, "abort"), frames_csv(30, 0.0)); },
       {"_abort_0.csv: no tracked hand"}},
      {"split_unknown",
       experiment("  split: teachr\n" + kGestures),
       none,
       {"e.yaml:6:10: feedback.split: expected one of: speaker, teacher, got 'teachr' (did you "
        "mean 'teacher'?)"}},
      {"split_key_misspelt",
       experiment("  splitt: teacher\n" + kGestures),
       none,
       {"e.yaml:6:3: feedback.splitt: unknown key; did you mean 'split'?"}},
      {"train_per_class_zero",
       experiment("  split: teacher\n  train_per_class: 0\n" + kGestures),
       none,
       {"e.yaml:7:20: feedback.train_per_class: expected integer in [1, 1000], got '0'"}},
      {"train_per_class_without_teacher_split",
       experiment("  train_per_class: 2\n" + kGestures),
       none,
       {"e.yaml:6:20: feedback.train_per_class: applies to feedback.split: teacher only"}},
      {"teacher_with_too_few_takes",
       // The tiny bank has 1 take of every class: 1 to train leaves none to advise with.
       experiment("  split: teacher\n  train_per_class: 1\n" + kGestures),
       none,
       {"bank/manifest.csv: feedback.split teacher: teacher 's0", "has too few takes of class "
        "go_left (1 take), go_right (1 take)", "feedback.train_per_class 1 needs at least 2 takes",
        "such as tools/make_gesture_bank --takes 2 --out DIR, and name it at e.yaml:11:"}},
      {"recording_missing",
       experiment(kGestures),
       [](const fs::path& b) { fs::remove(b / first_test(b, "go_home")); },
       {"manifest.csv:", "path: ", "_go_home_0.csv' does not exist"}},
  };
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class FeedbackBadInput : public ::testing::TestWithParam<Case> {};

TEST_P(FeedbackBadInput, ExitsWithStatus2NamingTheProblemAndWritesNothing) {
  const Case& c = GetParam();
  const fs::path cwd = test::temp_dir(std::string("feedback_") + c.name);
  fs::copy(tiny_bank(), cwd / "bank", fs::copy_options::recursive);
  c.damage(cwd / "bank");
  test::write_file(cwd / "e.yaml", c.experiment);
  const auto run = test::run_irl({"run", "e.yaml", "--results", "out", "--quiet"}, cwd);
  EXPECT_EQ(run.status, 2) << run.err;
  for (const auto& e : c.expected)
    EXPECT_NE(run.err.find(e), std::string::npos) << e << "\n" << run.err;
  EXPECT_FALSE(fs::exists(cwd / "out")) << "a results folder was created";
  EXPECT_FALSE(fs::exists(cwd / "cache" / "predictions")) << "a prediction cache was written";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, FeedbackBadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return std::string(param.param.name);
                         });

// A gesture bank named as the speech bank: what the recogniser reads (its descriptor's
// inputs) refuses it in irl validate already, not only once recognition fails.
TEST(FeedbackBadInput, ABankOfAnotherModalityIsRefusedByValidateAndRun) {
  const fs::path cwd = test::temp_dir("feedback_wrong_modality");
  fs::copy(tiny_bank(), cwd / "bank", fs::copy_options::recursive);
  test::write_file(cwd / "e.yaml",
                   experiment("  delivery: recorded\n"
                              "  integration: {plugin: unimodal, modality: speech}\n"
                              "  modalities:\n"
                              "    speech: {recognizer: {plugin: speech_docks}, bank: bank/manifest.csv}\n"));
  for (const std::string command : {"validate", "run"}) {
    SCOPED_TRACE(command);
    std::vector<std::string> args = {command, "e.yaml", "--results", "out"};
    if (command == "run") args.push_back("--quiet");
    const auto r = test::run_irl(args, cwd);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("e.yaml:9:56: feedback.modalities.speech.bank: bank/manifest.csv lists "
                         "'skeleton/s00_"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("which recogniser 'speech_docks' does not read (it reads .wav files): a "
                         "bank of another modality?"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(cwd / "out"));
  }
}

}  // namespace
}  // namespace irl
