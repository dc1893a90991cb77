// FNV-1a 64: the short content hash of configs, files, training sets and caches.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "irl/export.h"

namespace irl {

/// Incremental FNV-1a 64.
class Fnv1a final {
 public:
  constexpr void update(std::string_view bytes) {
    for (unsigned char c : bytes) {
      h_ ^= c;
      h_ *= 0x100000001b3ULL;
    }
  }
  /// Hashes the bytes of trivially copyable values (numbers, arrays of floats).
  template <class T>
  void update_values(std::span<const T> values) {
    update(std::string_view(reinterpret_cast<const char*>(values.data()), values.size_bytes()));
  }
  constexpr std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

/// FNV-1a 64 of a string.
constexpr std::uint64_t fnv1a(std::string_view text) {
  Fnv1a h;
  h.update(text);
  return h.value();
}

/// A short content hash of a file, or of a folder's files and their names (FNV-1a 64,
/// hex), for result metadata and cache keys.
IRL_API std::string file_hash(const std::filesystem::path& file);

}  // namespace irl
