#include "yaml_file.h"

#include <stdexcept>

#include <fmt/format.h>

namespace irl::speech {

void fail_at(const std::filesystem::path& file, const YAML::Mark& mark, const std::string& what) {
  throw std::invalid_argument(
      fmt::format("{}:{}:{}: {}", file.string(), mark.line + 1, mark.column + 1, what));
}

YAML::Node load_yaml_file(const std::filesystem::path& file, const std::string& what) {
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(file.string() + ": cannot open the " + what);
  } catch (const YAML::ParserException& e) {
    fail_at(file, e.mark, "malformed YAML: " + e.msg);
  }
}

}  // namespace irl::speech
