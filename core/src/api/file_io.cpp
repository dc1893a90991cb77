#include "irl/file_io.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace irl {

namespace fs = std::filesystem;

std::string read_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(file.string() + ": cannot read (I/O error)");
  return std::move(text).str();
}

std::string temp_suffix() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::string h = host;
  for (char& c : h)
    if (c == '/') c = '_';
  return (h.empty() ? "host" : h) + "." + std::to_string(getpid());
}

void write_file_atomically(const fs::path& file, std::string_view bytes) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + "." + temp_suffix());
  std::FILE* out = std::fopen(tmp.c_str(), "wb");
  if (out == nullptr)
    throw std::runtime_error(file.string() + ": cannot write (" + std::strerror(errno) + ")");
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
  const int write_error = errno;
  const bool closed = std::fclose(out) == 0;
  const int error = written ? errno : write_error;
  std::error_code ec;
  if (written && closed) fs::rename(tmp, file, ec);
  if (!written || !closed || ec) {
    const std::string reason = ec ? ec.message() : std::strerror(error);
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error(file.string() + ": cannot write (" + reason + ")");
  }
}

std::optional<double> parse_double(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || p != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.emplace_back(text.substr(start, at - start));  // npos - start: to the end
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

}  // namespace irl
