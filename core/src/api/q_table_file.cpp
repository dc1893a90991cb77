#include "irl/q_table_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace irl {

std::string q_table_csv(const Learner& learner, const Environment& env,
                        std::string_view environment_name) {
  std::string out = fmt::format("{}\nenvironment,{}\nstates,{}\nactions,{}\nstate", kQTableMagic,
                                environment_name, env.num_states(), env.num_actions());
  for (int a = 0; a < env.num_actions(); ++a) fmt::format_to(std::back_inserter(out), ",{}", env.action_name(a));
  out += '\n';
  for (int s = 0; s < env.num_states(); ++s) {
    fmt::format_to(std::back_inserter(out), "{}", s);
    for (int a = 0; a < env.num_actions(); ++a)
      fmt::format_to(std::back_inserter(out), ",{:.17g}", learner.value(s, a));
    out += '\n';
  }
  return out;
}

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

/// Reads the file line by line, each problem naming file, line and field.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& file) : file_(file), in_(file) {
    if (!in_) throw std::invalid_argument(fmt::format("{}: cannot be read", file.string()));
  }

  std::vector<std::string_view> next(std::string_view field) {
    if (!std::getline(in_, line_)) fail(field, "missing (the file ends early: damaged?)");
    ++number_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    return split(line_);
  }

  /// A "name,value" line; the value.
  std::string_view pair(std::string_view field) {
    const auto f = next(field);
    if (f.size() != 2 || f[0] != field)
      fail(field, fmt::format("expected '{},VALUE', got '{}'", field, line_));
    return f[1];
  }

  long long integer(std::string_view field) {
    const std::string_view text = pair(field);
    long long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
      fail(field, fmt::format("expected an integer, got '{}'", text));
    return v;
  }

  bool at_end() {
    std::string rest;
    while (std::getline(in_, rest))
      if (!rest.empty() && rest != "\r") return false;
    return true;
  }

  [[noreturn]] void fail(std::string_view field, const std::string& message) const {
    throw std::invalid_argument(
        fmt::format("{}:{}: {}: {}", file_.string(), number_ + (number_ == 0), field, message));
  }

  int line() const { return number_; }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::string line_;
  int number_ = 0;
};

}  // namespace

std::vector<double> read_q_table(const std::filesystem::path& file, const Environment& env,
                                 std::string_view environment_name) {
  Reader r(file);
  if (r.next("header") != std::vector<std::string_view>{kQTableMagic})
    r.fail("header", fmt::format("expected '{}': not a saved Q table", kQTableMagic));
  const std::string name(r.pair("environment"));
  if (!environment_name.empty() && name != environment_name)
    r.fail("environment", fmt::format("the table is of environment '{}', this experiment's is '{}'",
                                      name, environment_name));
  const int states = env.num_states(), actions = env.num_actions();
  if (const long long n = r.integer("states"); n != states)
    r.fail("states", fmt::format("the table has {} states, environment '{}' has {}", n, name, states));
  if (const long long n = r.integer("actions"); n != actions)
    r.fail("actions",
           fmt::format("the table has {} actions, environment '{}' has {}", n, name, actions));
  const auto header = r.next("state");
  if (header.size() != static_cast<std::size_t>(actions) + 1 || header[0] != "state")
    r.fail("state", "expected 'state' and one column per action");
  for (int a = 0; a < actions; ++a)
    if (header[static_cast<std::size_t>(a) + 1] != env.action_name(a))
      r.fail("state", fmt::format("column {} is action '{}', the environment's action {} is '{}'",
                                  a + 2, header[static_cast<std::size_t>(a) + 1], a,
                                  env.action_name(a)));
  std::vector<double> q(static_cast<std::size_t>(states) * static_cast<std::size_t>(actions));
  for (int s = 0; s < states; ++s) {
    const auto row = r.next("state " + std::to_string(s));
    const std::string field = "state " + std::to_string(s);
    if (row.size() != static_cast<std::size_t>(actions) + 1 || row[0] != std::to_string(s))
      r.fail(field, fmt::format("expected the state number {} and {} values", s, actions));
    for (int a = 0; a < actions; ++a) {
      const std::string_view text = row[static_cast<std::size_t>(a) + 1];
      double v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        r.fail(fmt::format("{}, {}", field, env.action_name(a)),
               fmt::format("expected a finite number, got '{}'", text));
      q[static_cast<std::size_t>(s) * static_cast<std::size_t>(actions) +
        static_cast<std::size_t>(a)] = v;
    }
  }
  if (!r.at_end()) r.fail("end", "more rows than the table's states (damaged?)");
  return q;
}

}  // namespace irl
