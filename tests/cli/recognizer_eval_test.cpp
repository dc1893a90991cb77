// irl recognizer eval measures a recogniser's dials: on simulated_recognizer over a
// bank of virtual recordings it gives back the dials it was set to, within sampling
// error, in the simulated.yaml it writes; and that file, used as a recogniser, imitates
// the recogniser measured (the same accuracy and mistakes within sampling error).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

/// The `key: number` lines of simulated.yaml.
std::map<std::string, double> dials(const fs::path& file) {
  std::map<std::string, double> out;
  std::istringstream in(test::read_file(file));
  for (std::string line; std::getline(in, line);) {
    const std::size_t colon = line.find(':');
    if (line.rfind("  ", 0) != 0 || colon == std::string::npos) continue;
    char* end = nullptr;
    const std::string value = line.substr(colon + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (end != value.c_str()) out[line.substr(2, colon - 2)] = v;
  }
  return out;
}

fs::path virtual_bank(const fs::path& dir) {
  const std::string command = test::source_path("tools/make_virtual_bank").string() +
                              " --speakers 3 --train-speakers 1 --takes 100 --out " +
                              (dir / "bank").string() + " > /dev/null";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  return dir / "bank" / "manifest.csv";
}

TEST(RecognizerEval, GivesBackTheDialsOfASimulatedRecognizer) {
  const fs::path dir = test::temp_dir("eval-simulated");
  const fs::path bank = virtual_bank(dir);  // 1,400 test recordings
  test::write_file(dir / "sim.yaml",
                   "recognizer: {plugin: simulated_recognizer, accuracy: 0.65, no_label: 0.1,\n"
                   "  mistakes: opposite, confidence_right_mean: 0.75, confidence_right_sd: 0.12,\n"
                   "  confidence_wrong_mean: 0.4, confidence_wrong_sd: 0.2}\n"
                   "bank: " + bank.string() + "\n");
  const auto run = test::run_irl({"recognizer", "eval", (dir / "sim.yaml").string(), "--out",
                                  (dir / "measured").string(), "--cache", (dir / "cache").string(),
                                  "--quiet"});
  ASSERT_EQ(run.status, 0) << run.err;
  auto d = dials(dir / "measured" / "simulated.yaml");
  const double n = 1400;
  EXPECT_NEAR(d["accuracy"], 0.65, 4 * std::sqrt(0.65 * 0.35 / n));
  EXPECT_NEAR(d["no_label"], 0.1, 4 * std::sqrt(0.1 * 0.9 / n));
  EXPECT_NEAR(d["confidence_right_mean"], 0.75, 4 * 0.12 / std::sqrt(0.65 * n));
  EXPECT_NEAR(d["confidence_right_sd"], 0.12, 0.15 * 0.12);
  EXPECT_NEAR(d["confidence_wrong_mean"], 0.4, 4 * 0.2 / std::sqrt(0.25 * n));
  EXPECT_NEAR(d["confidence_wrong_sd"], 0.2, 0.15 * 0.2);
  // Opposite mistakes: go_left is mistaken only for go_right.
  const auto rows = test::read_csv(dir / "measured" / "confusion.csv");
  ASSERT_EQ(rows[0][1], "go_left");
  ASSERT_EQ(rows[1][0], "go_left");
  EXPECT_GT(std::stoi(rows[1][2]), 0);  // heard go_right
  for (std::size_t j = 3; j + 1 < rows[1].size(); ++j) EXPECT_EQ(rows[1][j], "0") << rows[0][j];

  // The measured dials as a recogniser: an imitation of what was measured.
  std::string imitation = test::read_file(dir / "measured" / "simulated.yaml");
  imitation += "  seed: 7\nbank: " + bank.string() + "\n";
  test::write_file(dir / "imitation.yaml", imitation);
  const auto again = test::run_irl({"recognizer", "eval", (dir / "imitation.yaml").string(),
                                    "--out", (dir / "imitated").string(), "--cache",
                                    (dir / "cache").string(), "--quiet"});
  ASSERT_EQ(again.status, 0) << again.err;
  auto e = dials(dir / "imitated" / "simulated.yaml");
  EXPECT_NEAR(e["accuracy"], d["accuracy"], 4 * std::sqrt(2 * 0.65 * 0.35 / n));
  const auto imitated = test::read_csv(dir / "imitated" / "confusion.csv");
  for (std::size_t j = 3; j + 1 < imitated[1].size(); ++j)
    EXPECT_EQ(imitated[1][j], "0") << "the imitation makes the measured mistakes";
}

}  // namespace
}  // namespace irl
