// irl: the host of the interactive reinforcement learning framework. The commands and
// their usage are in command_table.cpp; main dispatches and turns errors into status.
#include <exception>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "util/errors.h"
#include "cli/command_table.h"

namespace {

bool asks_for_help(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string_view(argv[i]) == "--help" || std::string_view(argv[i]) == "-h") return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace irl;
  using namespace irl::cli;
  const std::string_view first = argc < 2 ? "" : argv[1];
  if (argc < 2) {
    fmt::print(stderr, "{}", overall_usage());
    return kExitBadInput;
  }
  if (first == "--help" || first == "-h") {
    fmt::print("{}", overall_usage());
    return kExitOk;
  }
  if (first == "--version") {
    fmt::print("{}", version_text());
    return kExitOk;
  }
  const Command* command = find_command(first);
  if (command == nullptr) {
    std::vector<std::string> names;
    for (const auto& c : commands()) names.emplace_back(c.name);
    const std::string hint = did_you_mean(std::string(first), names);
    fmt::print(stderr, "irl: unknown command '{}'{}\n{}", first,
               hint.empty() ? "" : " (" + hint + ")", overall_usage());
    return kExitBadInput;
  }
  if (asks_for_help(argc, argv)) {
    fmt::print("{}", command_usage(*command));
    return kExitOk;
  }
  try {
    return command->run(argc, argv);
  } catch (const ConfigError& e) {
    for (const auto& d : e.diagnostics()) fmt::print(stderr, "irl: error: {}\n", d.format());
    return kExitBadInput;
  } catch (const PluginError& e) {
    fmt::print(stderr, "irl: plugin error: {}\n", e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    fmt::print(stderr, "irl: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "irl: failed: {}\n", e.what());
    return kExitFailure;
  }
}
