#include "network_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "irl/file_io.h"
#include "irl/hash.h"

namespace irl::mlp {

namespace {

constexpr const char* kMagic = "irl-affordance-mlp 1";

class Reader {
 public:
  Reader(const std::filesystem::path& path, std::string text) : path_(path), in_(std::move(text)) {}

  /// The next line, split into its key and the rest.
  std::pair<std::string, std::string> line(const std::string& expected_key) {
    std::string l;
    ++number_;
    if (!std::getline(in_, l)) fail(fmt::format("ends before '{}'", expected_key));
    if (!l.empty() && l.back() == '\r') fail("Windows line endings (CR LF): the file was altered");
    const auto space = l.find(' ');
    std::string key = l.substr(0, space);
    if (key != expected_key) fail(fmt::format("expected '{}', found '{}'", expected_key, key));
    return {key, space == std::string::npos ? "" : l.substr(space + 1)};
  }

  long integer(const std::string& key, long lo, long hi) {
    const std::string v = line(key).second;
    long n = 0;
    auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc() || p != v.data() + v.size() || n < lo || n > hi)
      fail(fmt::format("'{}' must be an integer in [{}, {}], got '{}'", key, lo, hi, v));
    return n;
  }

  void matrix(const std::string& key, Eigen::MatrixXd& m) {
    std::istringstream values(line(key).second);
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) {
        std::string token;
        double v = 0;
        if (!(values >> token)) fail(fmt::format("'{}' has fewer than {} numbers", key, m.size()));
        auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
        if (ec != std::errc() || p != token.data() + token.size() || !std::isfinite(v))
          fail(fmt::format("'{}' holds '{}', not a finite number", key, token));
        m(r, c) = v;
      }
    std::string extra;
    if (values >> extra) fail(fmt::format("'{}' has more than {} numbers", key, m.size()));
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}:{}: {}", path_.string(), number_, what));
  }

 private:
  std::filesystem::path path_;
  std::istringstream in_;
  int number_ = 0;
};

}  // namespace

void save_network(const std::filesystem::path& path, const NetworkFile& file) {
  const Mlp& net = file.net;
  std::string text =
      fmt::format("{}\ninputs {}\nhidden {}\noutputs {}\noutput {}\n", kMagic, net.inputs,
                  net.hidden, net.outputs, net.sigmoid_output ? "sigmoid" : "linear");
  text += fmt::format("training_hash {}\nfinal_mse {}\n", file.training_hash, file.final_mse);
  for (const auto& [key, m] : {std::pair{"w1", &net.w1}, std::pair{"w2", &net.w2}}) {
    text += key;
    for (Eigen::Index r = 0; r < m->rows(); ++r)
      for (Eigen::Index c = 0; c < m->cols(); ++c) text += fmt::format(" {}", (*m)(r, c));
    text += '\n';
  }
  text += fmt::format("checksum {:016x}\n", fnv1a(text));
  write_file_atomically(path, text);
}

NetworkFile load_network(const std::filesystem::path& path) {
  const std::string text = read_file(path);

  const auto mark = text.rfind("checksum ");
  if (text.rfind(kMagic, 0) != 0)
    throw std::runtime_error(path.string() + ":1: not a saved affordance network (expected '" +
                             std::string(kMagic) + "')");
  if (mark == std::string::npos || (mark > 0 && text[mark - 1] != '\n'))
    throw std::runtime_error(path.string() + ": no checksum line: the file is truncated");
  const std::string stored = text.substr(mark + 9, 16);
  if (fmt::format("{:016x}", fnv1a(std::string_view(text).substr(0, mark))) != stored)
    throw std::runtime_error(path.string() +
                             ": checksum mismatch: the file was altered or damaged");

  Reader r(path, text.substr(0, mark));
  if (r.line("irl-affordance-mlp").second != "1")
    r.fail("unknown format version (this host reads 1)");
  NetworkFile file;
  Mlp& net = file.net;
  net.inputs = static_cast<int>(r.integer("inputs", 1, kMaxHidden));
  net.hidden = static_cast<int>(r.integer("hidden", 1, kMaxHidden));
  net.outputs = static_cast<int>(r.integer("outputs", 1, kMaxHidden));
  const std::string output = r.line("output").second;
  if (output != "linear" && output != "sigmoid") r.fail("'output' must be linear or sigmoid");
  net.sigmoid_output = output == "sigmoid";
  file.training_hash = r.line("training_hash").second;
  const std::string mse = r.line("final_mse").second;
  auto [end, ec] = std::from_chars(mse.data(), mse.data() + mse.size(), file.final_mse);
  if (ec != std::errc() || end != mse.data() + mse.size() || !std::isfinite(file.final_mse))
    r.fail("'final_mse' must be a finite number, got '" + mse + "'");
  net.w1.resize(net.hidden, net.inputs + 1);
  net.w2.resize(net.outputs, net.hidden + 1);
  r.matrix("w1", net.w1);
  r.matrix("w2", net.w2);
  return file;
}

}  // namespace irl::mlp
