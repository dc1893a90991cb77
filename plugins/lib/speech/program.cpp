#include "program.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "irl/file_io.h"

extern char** environ;

namespace irl::speech {

namespace {

/// The last `n` lines of a file ("" if it cannot be read).
std::string tail(const std::filesystem::path& file, int n) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const std::runtime_error&) {
    return "";
  }
  std::size_t at = text.size();
  while (at > 0 && text[at - 1] == '\n') --at;
  for (int lines = 0; at > 0; --at)
    if (text[at - 1] == '\n' && ++lines == n) break;
  return text.substr(at);
}

}  // namespace

void run_program(const std::vector<std::string>& command, const std::filesystem::path& log) {
  if (command.empty()) throw std::logic_error("run_program: no command");
  std::vector<char*> argv;
  for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int started = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  const std::string shown = fmt::format("{}", fmt::join(command, " "));
  if (started != 0)
    throw std::runtime_error(fmt::format("cannot run {}: {}", shown, std::strerror(started)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid: " + std::string(std::strerror(errno)));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  const std::string how = WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                            : fmt::format("signal {}", WTERMSIG(status));
  throw std::runtime_error(fmt::format("{} failed ({}); the end of its log {}:\n{}", shown, how,
                                       log.string(), tail(log, 8)));
}

std::filesystem::path adaptation_program(const std::string& name) {
  const bool sphinxtrain =
      name == "bw" || name == "mllr_solve" || name == "map_adapt" || name == "mllr_transform";
  const std::filesystem::path p =
      std::filesystem::path(sphinxtrain ? "/usr/lib/sphinxtrain" : "/usr/bin") / name;
  if (access(p.c_str(), X_OK) != 0)
    throw std::invalid_argument(fmt::format(
        "{}: missing; acoustic adaptation needs the Debian package {} (tools/install-deps.sh)",
        p.string(),
        sphinxtrain           ? "sphinxtrain"
        : name == "sphinx_fe" ? "sphinxbase-utils"
                              : "pocketsphinx"));
  return p;
}

}  // namespace irl::speech
