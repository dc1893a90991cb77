// Quoting for the shell commands the host writes (Slurm scripts, resubmit lines) or
// runs (sbatch, git, the plot scripts).
#pragma once

#include <string>

namespace irl {

/// `s` as one shell word: unchanged when it holds no special character, otherwise in
/// single quotes.
std::string shell_quote(const std::string& s);

}  // namespace irl
