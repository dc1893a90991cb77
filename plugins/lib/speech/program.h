// Running the external programs of acoustic adaptation (sphinxtrain's bw, mllr_solve,
// map_adapt, sphinxbase's sphinx_fe, pocketsphinx's mdef converter): a command line,
// its output collected in a log file, its failure an error that says what ran and what
// it printed last.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace irl::speech {

/// Runs `command` (command[0] a path to an executable; no shell), its standard output and
/// error appended to `log`, standard input empty. A program that cannot be started or
/// exits with a status other than 0 throws std::runtime_error with the command, the
/// status and the log's last lines.
void run_program(const std::vector<std::string>& command, const std::filesystem::path& log);

/// The path of sphinxtrain's program `name` (/usr/lib/sphinxtrain/NAME, where Debian's
/// sphinxtrain installs them) or of sphinxbase's or pocketsphinx's (/usr/bin/NAME);
/// std::invalid_argument naming the package to install when it is not there.
std::filesystem::path adaptation_program(const std::string& name);

}  // namespace irl::speech
