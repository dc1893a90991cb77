// The gesture bank tests' small bank: 3 subjects (1 in the train split), 2 takes per
// class, 2 threads, at a difficulty level (difficulty.h).
#pragma once

#include <filesystem>
#include <string>

#include "bank.h"

namespace irl::gesture::synth {

inline BankOptions small_bank(const std::filesystem::path& out,
                              const std::string& difficulty = std::string(kDefaultDifficulty.name),
                              int subjects = 3) {
  BankOptions o;
  o.out = out;
  o.subjects = subjects;
  o.train_subjects = 1;
  o.takes = 2;
  o.threads = 2;
  o.difficulty = difficulty;
  return o;
}

}  // namespace irl::gesture::synth
