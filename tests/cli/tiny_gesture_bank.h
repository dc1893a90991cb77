// The command-line tests' tiny gesture bank: 3 subjects (2 of them training), 1 take
// per class, made once per test process and difficulty level with irl_make_gesture_bank.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include "test_support.h"

namespace irl::test {

inline const std::filesystem::path& tiny_gesture_bank(const std::string& difficulty = "default") {
  static std::map<std::string, std::filesystem::path> banks;
  auto& dir = banks[difficulty];
  if (dir.empty()) {
    const std::filesystem::path d = shared_temp_dir("feedback_bank_" + difficulty);
    const std::filesystem::path tool =
        std::filesystem::path(IRL_EXE).parent_path() / "irl_make_gesture_bank";
    const std::string command = tool.string() + " --out " + (d / "bank").string() +
                                " --subjects 3 --train-subjects 2 --takes 1 --difficulty " +
                                difficulty + " > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("irl_make_gesture_bank failed");
    dir = d / "bank";
  }
  return dir;
}

}  // namespace irl::test
