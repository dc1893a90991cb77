#include "util/errors.h"

#include <fmt/format.h>

#include <algorithm>

#include "irl/edit_distance.h"

namespace irl {

std::string Origin::where() const {
  if (file.empty()) return "command line";
  if (line == 0) return file;
  return fmt::format("{}:{}:{}", file, line, column);
}

std::string Diagnostic::format() const {
  if (key.empty()) return fmt::format("{}: {}", origin.where(), message);
  return fmt::format("{}: {}: {}", origin.where(), key, message);
}

static std::string join_diagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.format();
  }
  return text;
}

// One message per problem, even when it recurs (in every point of a sweep, say).
static std::vector<Diagnostic> unique_diagnostics(std::vector<Diagnostic> diagnostics) {
  std::vector<Diagnostic> unique;
  for (auto& d : diagnostics) {
    const std::string text = d.format();
    const bool seen = std::any_of(unique.begin(), unique.end(),
                                  [&](const Diagnostic& u) { return u.format() == text; });
    if (!seen) unique.push_back(std::move(d));
  }
  return unique;
}

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : ConfigError(unique_diagnostics(std::move(diagnostics)), 0) {}

ConfigError::ConfigError(std::vector<Diagnostic> unique, int)
    : std::runtime_error(join_diagnostics(unique)), diagnostics_(std::move(unique)) {}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 0;
  for (const auto& candidate : known) {
    const std::size_t d = edit_distance(name, candidate);
    if (best.empty() || d < best_distance) {
      best = candidate;
      best_distance = d;
    }
  }
  // Close means at most a third of the name differs, and two edits are always allowed
  // (a swapped pair of letters is two).
  if (best.empty() || best_distance > std::max<std::size_t>(2, name.size() / 3)) return "";
  return fmt::format("did you mean '{}'?", best);
}

}  // namespace irl
