// The speech library's YAML lists (sentences, filler words) read with their errors
// named by file, line and column.
#pragma once

#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

namespace irl::speech {

/// std::invalid_argument "FILE:LINE:COLUMN: what".
[[noreturn]] void fail_at(const std::filesystem::path& file, const YAML::Mark& mark,
                          const std::string& what);
/// The file's YAML; a missing file is "FILE: cannot open the <what>", malformed YAML
/// names its place.
YAML::Node load_yaml_file(const std::filesystem::path& file, const std::string& what);

}  // namespace irl::speech
