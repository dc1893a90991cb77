// Writing a text file whole.
#pragma once

#include <filesystem>
#include <string>

namespace irl {

/// Writes `text` to `path` (the folder must exist); an I/O failure throws.
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace irl
