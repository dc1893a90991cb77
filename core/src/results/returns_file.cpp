#include "results/returns_file.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "util/errors.h"
#include "irl/file_io.h"

namespace irl {

namespace fs = std::filesystem;

namespace {

constexpr char kNpyMagic[] = "\x93NUMPY";
constexpr std::size_t kNpyMagicSize = 6;

/// The NumPy 1.0 header of a C-order float32 matrix, padded so that the data starts at
/// a multiple of 64 bytes, as NumPy writes it.
std::string npy_header(int agents, int episodes) {
  std::string dict = fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': ({}, {}), }}",
                                 agents, episodes);
  const std::size_t unpadded = kNpyMagicSize + 4 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  std::string header(kNpyMagic, kNpyMagicSize);
  header += '\x01';
  header += '\x00';
  header += static_cast<char>(dict.size() & 0xff);
  header += static_cast<char>(dict.size() >> 8);
  return header + dict;
}

std::uint32_t little_endian(std::uint32_t v) {
  if constexpr (std::endian::native == std::endian::big)
    v = (v >> 24) | ((v >> 8) & 0xff00) | ((v << 8) & 0xff0000) | (v << 24);
  return v;
}

/// The text of recently formatted doubles, by their bits: an agent's returns take few
/// distinct values (about 150 in 50,000 on the cleaning table), and copying a remembered
/// text costs a tenth of formatting it again. A direct-mapped table, one per row; a miss
/// formats with fmt and takes the slot. The bytes are fmt's either way.
class FormattedDoubles {
 public:
  /// Writes the shortest round-trip form of `value` at `out`; returns the end.
  char* write(double value, char* out) {
    const auto bits = std::bit_cast<std::uint64_t>(value);
    Slot& slot = slots_[(bits * 0x9E3779B97F4A7C15ull) >> (64 - kBits)];
    if (slot.size == 0 || slot.bits != bits) {
      char* end = fmt::format_to(slot.text, FMT_COMPILE("{}"), value);
      slot.size = static_cast<unsigned char>(end - slot.text);
      slot.bits = bits;
    }
    std::memcpy(out, slot.text, slot.size);
    return out + slot.size;
  }

 private:
  static constexpr int kBits = 9;
  struct Slot {
    std::uint64_t bits = 0;
    unsigned char size = 0;  ///< 0: empty
    char text[31] = {};      ///< fmt's shortest form of a double takes at most 24
  };
  Slot slots_[1 << kBits];
};

std::string csv_row(int agent, std::span<const double> returns) {
  // fmt's shortest round-trip form of a double takes at most 24 characters, the comma one
  // more; written straight into the row.
  FormattedDoubles formatted;
  std::string row(returns.size() * 25 + 16, '\0');
  char* p = fmt::format_to(row.data(), FMT_COMPILE("{}"), agent);
  for (double r : returns) {
    *p++ = ',';
    p = formatted.write(r, p);
  }
  *p++ = '\n';
  row.resize(static_cast<std::size_t>(p - row.data()));
  return row;
}

std::string npy_row(std::span<const double> returns) {
  std::string row(returns.size() * 4, '\0');
  for (std::size_t e = 0; e < returns.size(); ++e) {
    const std::uint32_t bits =
        little_endian(std::bit_cast<std::uint32_t>(static_cast<float>(returns[e])));
    std::memcpy(row.data() + 4 * e, &bits, 4);
  }
  return row;
}

std::vector<double> csv_window_means(const fs::path& file, int episodes, int window) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": missing");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file.string() + ": empty (damaged point)");
  // The header: agent,1,2,...,E.
  std::string expected = "agent";
  for (int e = 1; e <= episodes; ++e) fmt::format_to(std::back_inserter(expected), ",{}", e);
  if (line != expected) {
    const auto fields = std::count(line.begin(), line.end(), ',') + 1;
    throw InputError(
        fmt::format("{}:1: expected the header agent,1,...,{} ({} fields), got {} fields",
                    file.string(), episodes, episodes + 1, fields));
  }
  std::vector<double> means;
  for (int number = 2; std::getline(in, line); ++number) {
    const char* p = line.data();
    const char* end = p + line.size();
    int fields = 0;
    double sum = 0;
    while (true) {
      const char* comma =
          static_cast<const char*>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
      const char* stop = comma == nullptr ? end : comma;
      const std::optional<double> parsed = parse_double({p, static_cast<std::size_t>(stop - p)});
      if (!parsed)
        throw InputError(fmt::format("{}:{}: '{}' is not a finite number", file.string(), number,
                                     std::string(p, stop)));
      const double v = *parsed;
      if (fields == 0 && v != static_cast<double>(number - 2))
        throw InputError(fmt::format("{}:{}: the row of agent {} holds agent '{}'", file.string(),
                                     number, number - 2, std::string(p, stop)));
      if (fields > episodes - window) sum += v;
      ++fields;
      if (comma == nullptr) break;
      p = comma + 1;
    }
    if (fields != episodes + 1)
      throw InputError(fmt::format("{}:{}: {} fields, the header has {}", file.string(), number,
                                   fields, episodes + 1));
    means.push_back(sum / window);
  }
  if (in.bad()) throw InputError(file.string() + ": cannot be read");
  if (means.empty()) throw InputError(file.string() + ": no agents (damaged point)");
  return means;
}

std::vector<double> npy_window_means(const fs::path& file, int episodes, int window) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": missing");
  char prefix[10] = {};
  in.read(prefix, sizeof prefix);
  if (!in || std::memcmp(prefix, kNpyMagic, kNpyMagicSize) != 0 || prefix[6] != 1)
    throw InputError(file.string() + ": not a NumPy 1.0 file");
  const std::size_t header_size = static_cast<unsigned char>(prefix[8]) |
                                  static_cast<std::size_t>(static_cast<unsigned char>(prefix[9]))
                                      << 8;
  std::string dict(header_size, '\0');
  in.read(dict.data(), static_cast<std::streamsize>(header_size));
  if (!in) throw InputError(file.string() + ": its header is cut short");
  if (dict.find("'descr': '<f4'") == std::string::npos ||
      dict.find("'fortran_order': False") == std::string::npos)
    throw InputError(file.string() +
                     ": expected little-endian float32 in C order ('<f4', fortran_order False)");
  const auto shape_at = dict.find("'shape': (");
  long long agents = -1, columns = -1;
  if (shape_at != std::string::npos) {
    const char* p = dict.data() + shape_at + 10;
    const char* end = dict.data() + dict.size();
    auto [q, ec] = std::from_chars(p, end, agents);
    if (ec == std::errc() && end - q > 2 && q[0] == ',' && q[1] == ' ')
      std::from_chars(q + 2, end, columns);
  }
  if (agents < 1 || columns < 0)
    throw InputError(file.string() + ": expected a shape (agents, episodes) with agents >= 1");
  if (columns != episodes)
    throw InputError(
        fmt::format("{}: {} episodes, curve.csv has {}", file.string(), columns, episodes));
  const auto data_size =
      static_cast<std::uintmax_t>(agents) * static_cast<std::uintmax_t>(episodes) * 4;
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size != 10 + header_size + data_size)
    throw InputError(fmt::format("{}: {} bytes, a ({}, {}) float32 matrix takes {}", file.string(),
                                 ec ? 0 : size, agents, episodes, 10 + header_size + data_size));
  std::vector<double> means;
  std::vector<std::uint32_t> row(static_cast<std::size_t>(episodes));
  for (long long a = 0; a < agents; ++a) {
    in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row.size() * 4));
    if (!in) throw InputError(fmt::format("{}: agent {}: cannot be read", file.string(), a));
    double sum = 0;
    for (int e = 0; e < episodes; ++e) {
      const float v = std::bit_cast<float>(little_endian(row[static_cast<std::size_t>(e)]));
      if (!std::isfinite(v))
        throw InputError(
            fmt::format("{}: agent {}, episode {}: not a finite number", file.string(), a, e + 1));
      if (e >= episodes - window) sum += v;
    }
    means.push_back(sum / window);
  }
  return means;
}

}  // namespace

fs::path find_returns_file(const fs::path& point_dir) {
  for (const ReturnsFormat f : {ReturnsFormat::csv, ReturnsFormat::npy})
    if (fs::is_regular_file(point_dir / returns_file_name(f)))
      return point_dir / returns_file_name(f);
  return {};
}

ReturnsWriter::ReturnsWriter(fs::path file, ReturnsFormat format, int agents, int episodes)
    : file_(std::move(file)), format_(format), agents_(agents), episodes_(episodes) {
  out_ = std::fopen(file_.c_str(), "wb");
  if (out_ == nullptr)
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", file_.string(), std::strerror(errno)));
  if (format_ == ReturnsFormat::npy) {
    write(npy_header(agents_, episodes_));
  } else {
    std::string header = "agent";
    for (int e = 1; e <= episodes_; ++e) fmt::format_to(std::back_inserter(header), ",{}", e);
    write(header + '\n');
  }
}

ReturnsWriter::~ReturnsWriter() {
  if (out_ != nullptr) std::fclose(out_);
}

void ReturnsWriter::write(const std::string& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), out_) != bytes.size())
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", file_.string(), std::strerror(errno)));
}

void ReturnsWriter::add(int agent, std::span<const double> returns) {
  if (agent < 0 || agent >= agents_ || returns.size() != static_cast<std::size_t>(episodes_))
    throw std::logic_error(fmt::format("{}: agent {} with {} returns does not fit ({}, {})",
                                       file_.string(), agent, returns.size(), agents_, episodes_));
  std::string row = format_ == ReturnsFormat::npy ? npy_row(returns) : csv_row(agent, returns);
  std::lock_guard lock(mutex_);
  if (agent != next_) {
    waiting_.emplace(agent, std::move(row));
    return;
  }
  write(row);
  ++next_;
  for (auto it = waiting_.begin(); it != waiting_.end() && it->first == next_;
       it = waiting_.erase(it), ++next_)
    write(it->second);
}

void ReturnsWriter::close() {
  std::lock_guard lock(mutex_);
  if (next_ != agents_)
    throw std::logic_error(
        fmt::format("{}: {} of {} agents written", file_.string(), next_, agents_));
  const bool failed = std::fflush(out_) != 0 || std::ferror(out_) != 0;
  const int error = errno;
  std::fclose(out_);
  out_ = nullptr;
  if (failed)
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", file_.string(), std::strerror(error)));
}

std::vector<double> window_means(const fs::path& file, int episodes, int window) {
  return file.extension() == ".npy" ? npy_window_means(file, episodes, window)
                                    : csv_window_means(file, episodes, window);
}

}  // namespace irl
