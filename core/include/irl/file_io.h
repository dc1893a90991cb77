// The small file and text helpers that the host, the plugins and the tools share:
// read a whole file, write one atomically, parse a number strictly, split a line.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "irl/export.h"

namespace irl {

/// The whole file. A file that cannot be opened or read throws std::runtime_error
/// "FILE: cannot read (reason)".
IRL_API std::string read_file(const std::filesystem::path& file);

/// Writes `bytes` to a temporary file beside `file` (".NAME.HOST.PID", unique on a shared
/// file system) and renames it into place, so that a reader sees the old file or the
/// new one, never a part of it; creates the folder. On failure the temporary file is
/// removed and std::runtime_error names `file` and the reason.
IRL_API void write_file_atomically(const std::filesystem::path& file, std::string_view bytes);

/// "<host>.<pid>": what makes a temporary name unique on a shared file system.
IRL_API std::string temp_suffix();

/// `text` as a double when all of it is one finite number in C++'s plain decimal or
/// scientific form ("0.5", "-1e-3"); no spaces, no sign '+', no "inf" or "nan".
IRL_API std::optional<double> parse_double(std::string_view text);

/// `text` cut at every `separator`: "a,,b" gives {"a", "", "b"}, "" gives {""}.
IRL_API std::vector<std::string> split(std::string_view text, char separator);

}  // namespace irl
