// irl/hash.h's file_hash.
#include "irl/hash.h"

#include <algorithm>
#include <fstream>
#include <vector>

#include <fmt/format.h>

namespace irl {

namespace fs = std::filesystem;

std::string file_hash(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) {
    // A folder (a depth recording, a model): its files' names and contents, in order.
    std::vector<fs::path> files;
    for (const auto& f : fs::recursive_directory_iterator(file, ec))
      if (f.is_regular_file()) files.push_back(f.path());
    std::sort(files.begin(), files.end());
    Fnv1a h;
    for (const auto& f : files) h.update(fs::relative(f, file).string() + ":" + file_hash(f) + "|");
    return fmt::format("{:016x}", h.value());
  }
  std::ifstream in(file, std::ios::binary);
  Fnv1a h;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
    h.update(std::string_view(buffer, static_cast<std::size_t>(in.gcount())));
  return fmt::format("{:016x}", h.value());
}

}  // namespace irl
