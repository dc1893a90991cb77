// Saving and loading a Growing When Required network; the format is in gwr_file.h.
#include "gwr_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "irl/file_io.h"
#include "irl/hash.h"

namespace irl::gesture {

namespace {

constexpr std::string_view kMagic = "irl-gwr 1";
constexpr std::string_view kChecksumKey = "checksum ";

// The parameters in file order; a new field goes at the end with a new format version.
constexpr std::pair<const char*, double GwrParams::*> kRealParams[] = {
    {"activity_threshold", &GwrParams::activity_threshold},
    {"habituation_threshold", &GwrParams::habituation_threshold},
    {"eps_b", &GwrParams::eps_b},
    {"eps_n", &GwrParams::eps_n},
    {"tau_b", &GwrParams::tau_b},
    {"tau_n", &GwrParams::tau_n},
    {"kappa", &GwrParams::kappa},
    {"label_increment", &GwrParams::label_increment},
    {"label_decay", &GwrParams::label_decay},
};
constexpr std::pair<const char*, int GwrParams::*> kIntParams[] = {
    {"max_age", &GwrParams::max_age},
    {"max_nodes", &GwrParams::max_nodes},
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  /// The next line's fields after its key, which must be `key`.
  std::vector<std::string_view> line(std::string_view key) {
    ++number_;
    if (pos_ >= text_.size()) fail(fmt::format("ends before '{}'", key));
    auto end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view l = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    if (!l.empty() && l.back() == '\r') fail("Windows line endings (CR LF): the file was altered");
    std::vector<std::string_view> fields;
    for (std::size_t p = 0; p <= l.size();) {
      auto q = l.find(' ', p);
      if (q == std::string_view::npos) q = l.size();
      fields.push_back(l.substr(p, q - p));
      p = q + 1;
    }
    if (fields.front() != key) fail(fmt::format("expected '{}', found '{}'", key, fields.front()));
    fields.erase(fields.begin());
    return fields;
  }

  /// A line `key <count numbers>`.
  std::vector<double> reals(std::string_view key, std::size_t count) {
    const auto fields = line(key);
    if (fields.size() != count)
      fail(fmt::format("'{}' needs {} numbers, found {}", key, count, fields.size()));
    std::vector<double> out(count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::string_view f = fields[i];
      auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), out[i]);
      if (f.empty() || ec != std::errc() || p != f.data() + f.size() || !std::isfinite(out[i]))
        fail(fmt::format("'{}' holds '{}', not a finite number", key, f));
    }
    return out;
  }

  /// A line `key <count integers>`, each in [lo, hi].
  std::vector<long> integers(std::string_view key, std::size_t count, long lo, long hi) {
    const auto fields = line(key);
    if (fields.size() != count)
      fail(fmt::format("'{}' needs {} integers, found {}", key, count, fields.size()));
    std::vector<long> out(count);
    for (std::size_t i = 0; i < count; ++i) {
      const std::string_view f = fields[i];
      auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), out[i]);
      if (f.empty() || ec != std::errc() || p != f.data() + f.size() || out[i] < lo || out[i] > hi)
        fail(fmt::format("'{}' must hold integers in [{}, {}], found '{}'", key, lo, hi, f));
    }
    return out;
  }

  /// Runs `check`, turning its std::invalid_argument into one naming this line.
  template <class F>
  void checked(F&& check) {
    try {
      check();
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    } catch (const std::out_of_range& e) {
      fail(e.what());
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(fmt::format("{}:{}: {}", source_, number_, what));
  }

  bool at_end() const { return pos_ >= text_.size(); }

 private:
  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

int line_of(std::string_view text, std::size_t offset) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

}  // namespace

std::string gwr_to_text(const Gwr& net) {
  const GwrParams& p = net.params();
  std::string text =
      fmt::format("{}\ndimension {}\nlabels {}\n", kMagic, net.dimension(), net.labels());
  for (const auto& [key, field] : kRealParams) text += fmt::format("{} {}\n", key, p.*field);
  for (const auto& [key, field] : kIntParams) text += fmt::format("{} {}\n", key, p.*field);
  text += fmt::format("nodes {}\n", net.size());
  for (int i = 0; i < net.size(); ++i) {
    text += fmt::format("node {}", net.habituation(i));
    for (double v : net.weight(i)) text += fmt::format(" {}", v);
    text += '\n';
  }
  const auto edges = net.edges();
  text += fmt::format("edges {}\n", edges.size());
  for (const GwrEdge& e : edges) text += fmt::format("edge {} {} {}\n", e.i, e.j, e.age);
  if (net.labels() > 0)
    for (int i = 0; i < net.size(); ++i) {
      text += "histogram";
      for (double c : net.histogram(i)) text += fmt::format(" {}", c);
      text += '\n';
    }
  text += fmt::format("{}{:016x}\n", kChecksumKey, fnv1a(text));
  return text;
}

Gwr gwr_from_text(std::string_view text, const std::string& source) {
  if (!text.starts_with(std::string(kMagic) + "\n"))
    throw std::invalid_argument(
        fmt::format("{}:1: not a saved GWR network of format 1 (expected '{}')", source, kMagic));
  const auto mark = text.rfind(kChecksumKey);
  if (mark == std::string_view::npos || text[mark - 1] != '\n')
    throw std::invalid_argument(
        fmt::format("{}: no checksum line at the end: the file is truncated", source));
  const std::string_view stored = text.substr(mark + kChecksumKey.size());
  if (stored.size() != 17 || stored.back() != '\n' ||
      fmt::format("{:016x}", fnv1a(text.substr(0, mark))) != stored.substr(0, 16))
    throw std::invalid_argument(
        fmt::format("{}:{}: checksum mismatch: the file was altered, damaged or truncated", source,
                    line_of(text, mark)));

  Reader r(text.substr(0, mark), source);
  r.line("irl-gwr");
  const int dimension = static_cast<int>(r.integers("dimension", 1, 1, 1 << 20)[0]);
  const int labels = static_cast<int>(r.integers("labels", 1, 0, 1 << 20)[0]);
  GwrParams params;
  // Checked one at a time, so a bad value is reported on its own line.
  for (const auto& [key, field] : kRealParams) {
    params.*field = r.reals(key, 1)[0];
    r.checked([&] { params.validate(); });
  }
  for (const auto& [key, field] : kIntParams) {
    params.*field = static_cast<int>(r.integers(key, 1, 0, 1 << 30)[0]);
    r.checked([&] { params.validate(); });
  }
  Gwr net(dimension, labels, params);
  const auto nodes = static_cast<std::size_t>(r.integers("nodes", 1, 0, params.max_nodes)[0]);
  // Every node has a histogram line of `labels` counts, two bytes each at least: refuse
  // counts the text cannot hold before setting memory aside for them (a 4 kB file took
  // more than 2 GB).
  if (labels > 0 && nodes * (2 * static_cast<std::size_t>(labels) + 10) > mark)
    r.fail(fmt::format("{} nodes of {} label counts each cannot fit in this file", nodes, labels));
  for (std::size_t i = 0; i < nodes; ++i) {
    const std::vector<double> v = r.reals("node", static_cast<std::size_t>(dimension) + 1);
    r.checked(
        [&] { net.add_node(Eigen::Map<const Eigen::VectorXd>(v.data() + 1, dimension), v[0]); });
  }
  const long max_edges = static_cast<long>(nodes) * (static_cast<long>(nodes) - 1) / 2;
  const long edges = r.integers("edges", 1, 0, max_edges)[0];
  for (long k = 0; k < edges; ++k) {
    const auto e = r.integers("edge", 3, 0, std::max<long>(params.max_age, params.max_nodes));
    if (e[0] >= e[1]) r.fail(fmt::format("edge {} {} must join nodes i < j", e[0], e[1]));
    r.checked([&] {
      const int i = static_cast<int>(e[0]);
      const int j = static_cast<int>(e[1]);
      if (net.edge_age(i, j))
        throw std::invalid_argument(fmt::format("edge {} {} given twice", i, j));
      net.set_edge(i, j, static_cast<int>(e[2]));
    });
  }
  if (labels > 0)
    for (std::size_t i = 0; i < nodes; ++i) {
      const std::vector<double> counts = r.reals("histogram", static_cast<std::size_t>(labels));
      r.checked([&] { net.set_histogram(static_cast<int>(i), counts); });
    }
  if (!r.at_end()) r.fail("unexpected content before the checksum line");
  return net;
}

void save_gwr(const std::filesystem::path& path, const Gwr& net) {
  const std::string text = gwr_to_text(net);
  write_file_atomically(path, text);
}

Gwr load_gwr(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot open the GWR network file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return gwr_from_text(buffer.str(), path.string());
}

}  // namespace irl::gesture
