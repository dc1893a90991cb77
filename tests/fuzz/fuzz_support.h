// What the fuzz targets share. The readers read files, so each input is written to a
// file in a scratch folder of this process (removed at exit). A target catches only
// the exceptions its reader documents; anything else escapes, std::terminate aborts,
// and libFuzzer reports it as a crash.
#pragma once

#include <unistd.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "irl/hash.h"

namespace irl::fuzz {

/// This process's scratch folder, created on first use and removed at exit.
inline const std::filesystem::path& scratch() {
  // Never destroyed, so that the exit handler can still use it.
  static const std::filesystem::path* dir = [] {
    const auto* d = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                              ("irl-fuzz-" + std::to_string(getpid())));
    std::filesystem::create_directories(*d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch(), ec);
    });
    return d;
  }();
  return *dir;
}

/// Writes `bytes` to `file` (replacing it) and returns the path.
inline std::filesystem::path write_file(const std::filesystem::path& file, std::string_view bytes) {
  // A new file, not the old one truncated: ext4 flushes a truncated and rewritten file
  // to disk on close (auto_da_alloc), which cut the targets to 200 runs a second.
  std::error_code ec;
  std::filesystem::remove(file, ec);
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) std::abort();  // the target itself is broken: no point in fuzzing on
  return file;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The saved-network formats end in "checksum <FNV-1a 64 of the bytes before, 16 hex
/// digits>": an input that ends so is used as it is (the checksum path), any other gets
/// such a line appended, so that mutations reach the parser behind the checksum.
inline std::string sealed(std::string_view input) {
  constexpr std::string_view key = "checksum ";
  const std::size_t line = input.size() >= key.size() + 17 ? input.size() - key.size() - 17 : 0;
  if (input.size() >= key.size() + 17 && input.substr(line, key.size()) == key &&
      input.back() == '\n' && (line == 0 || input[line - 1] == '\n'))
    return std::string(input);
  char sum[32];
  std::snprintf(sum, sizeof sum, "%016" PRIx64 "\n", fnv1a(input));
  return std::string(input) + std::string(key) + sum;
}

/// An expected error must say what is wrong.
inline void check_message(const char* what) {
  if (what == nullptr || *what == '\0') std::abort();
}

}  // namespace irl::fuzz
