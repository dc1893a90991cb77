#include "confusion_file.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "irl/file_io.h"

namespace irl::simulated {

Confusion read_confusion(const std::filesystem::path& file,
                         const std::vector<std::string>& classes) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  const std::size_t k = classes.size();
  Confusion out;
  out.counts.assign(k, std::vector<double>(k + 1, 0.0));
  std::vector<std::size_t> column;  // the file's column j is our column[j]
  std::vector<bool> seen(k, false);
  int number = 0;
  for (const std::string& raw : split(text, '\n')) {
    ++number;
    std::string line = raw;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line, ',');
    auto fail = [&](const std::string& what) {
      throw std::invalid_argument(fmt::format("{}:{}: {}", file.string(), number, what));
    };
    auto index = [&](const std::string& name) {
      const auto it = std::find(classes.begin(), classes.end(), name);
      if (it == classes.end())
        fail(fmt::format("'{}' is no class of the environment (its classes: {})", name,
                         fmt::join(classes, ", ")));
      return static_cast<std::size_t>(it - classes.begin());
    };
    if (column.empty()) {
      if (fields.size() < 3 || fields[0] != "true" || fields.back() != "none")
        fail("the header must be true,CLASS,...,none (as irl recognizer eval writes confusion.csv)");
      for (std::size_t j = 1; j + 1 < fields.size(); ++j) column.push_back(index(fields[j]));
      column.push_back(k);
      continue;
    }
    if (fields.size() != column.size() + 1)
      fail(fmt::format("{} fields, the header has {}", fields.size(), column.size() + 1));
    const std::size_t t = index(fields[0]);
    if (seen[t]) fail(fmt::format("class '{}' has a second row", fields[0]));
    seen[t] = true;
    for (std::size_t j = 0; j < column.size(); ++j) {
      const auto v = parse_double(fields[j + 1]);
      if (!v || *v < 0) fail(fmt::format("'{}' is no count (a number >= 0)", fields[j + 1]));
      out.counts[t][column[j]] += *v;
    }
  }
  if (column.empty()) throw std::invalid_argument(file.string() + ": empty: no header");
  return out;
}

}  // namespace irl::simulated
