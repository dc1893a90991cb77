// The saved network: a small text file, so that a trained affordance network can be
// read, diffed and reused.
//
//   irl-affordance-mlp 1
//   inputs 20
//   hidden 30
//   outputs 13
//   output linear                   (or sigmoid)
//   training_hash 0123456789abcdef  (hash of the training set and settings)
//   final_mse 1.2e-05
//   w1 <hidden x (inputs + 1) numbers, row by row, biases last>
//   w2 <outputs x (hidden + 1) numbers>
//   checksum <FNV-1a 64 of every byte before this line, hex>
#pragma once

#include <filesystem>
#include <string>

#include "mlp.h"

namespace irl::mlp {

struct NetworkFile {
  Mlp net;
  std::string training_hash;
  double final_mse = 0;
};

/// Writes the file atomically (a temporary file renamed into place).
void save_network(const std::filesystem::path& path, const NetworkFile& file);

/// Reads and checks a file; any problem (missing, truncated, altered, malformed)
/// throws std::runtime_error naming the file, the line and what is wrong.
NetworkFile load_network(const std::filesystem::path& path);

}  // namespace irl::mlp
