#include "config/returns_format.h"

#include <stdexcept>

namespace irl {

ReturnsFormat returns_format(const std::string& name) {
  if (name == "npy") return ReturnsFormat::npy;
  if (name == "csv") return ReturnsFormat::csv;
  throw std::invalid_argument("unknown returns format '" + name + "'");
}

const char* returns_file_name(ReturnsFormat format) {
  return format == ReturnsFormat::npy ? "returns.npy" : "returns.csv";
}

}  // namespace irl
