// run.returns_format: the format of a point's per-agent returns file
// (results/returns_file.h writes and reads it).
#pragma once

#include <string>

namespace irl {

enum class ReturnsFormat { csv, npy };

/// run.returns_format's values.
inline constexpr const char* kReturnsFormats[] = {"csv", "npy"};

/// The format named "csv" or "npy".
ReturnsFormat returns_format(const std::string& name);

/// "returns.csv" or "returns.npy".
const char* returns_file_name(ReturnsFormat format);

}  // namespace irl
