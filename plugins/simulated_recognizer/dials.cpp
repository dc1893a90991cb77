#include "dials.h"

#include <algorithm>
#include <utility>

#include "irl/file_io.h"

namespace irl::simulated {

Prediction answer(const Dials& dials, int label, Rng& rng) {
  const auto c = static_cast<std::size_t>(label);
  const double u = rng.uniform();
  if (u < dials.accuracy[c]) return {label, dials.right.draw(rng)};
  if (u < dials.accuracy[c] + dials.no_label[c]) return {kNoLabel, 0.0};
  const std::vector<double>& row = dials.mistakes[c];
  const std::size_t k = row.size();
  double total = 0;
  for (std::size_t j = 0; j < k; ++j) total += j == c ? 0 : row[j];
  int heard = kNoLabel;
  if (total > 0) {
    double x = rng.uniform() * total;
    for (std::size_t j = 0; j < k && heard == kNoLabel; ++j) {
      if (j == c || row[j] <= 0) continue;
      if (x < row[j]) heard = static_cast<int>(j);
      x -= row[j];
    }
    if (heard == kNoLabel)  // rounding: the last class with weight
      for (std::size_t j = k; j-- > 0 && heard == kNoLabel;)
        if (j != c && row[j] > 0) heard = static_cast<int>(j);
  } else {
    if (k < 2) return {label, dials.right.draw(rng)};  // one class: no mistake to make
    auto j = static_cast<std::size_t>(rng.below(static_cast<std::uint32_t>(k - 1)));
    heard = static_cast<int>(j >= c ? j + 1 : j);
  }
  return {heard, dials.wrong.draw(rng)};
}

std::vector<std::vector<double>> uniform_mistakes(std::size_t classes) {
  std::vector<std::vector<double>> m(classes, std::vector<double>(classes, 1.0));
  for (std::size_t c = 0; c < classes; ++c) m[c][c] = 0;
  return m;
}

namespace {

constexpr std::pair<const char*, const char*> kOpposites[] = {
    {"left", "right"}, {"up", "down"}, {"north", "south"}, {"east", "west"},
    {"forward", "backward"}};

/// `name` with its first word that has an opposite swapped for it ("" if none).
std::string opposite(const std::string& name) {
  std::vector<std::string> words = split(name, '_');
  for (auto& w : words)
    for (const auto& [a, b] : kOpposites)
      if (w == a || w == b) {
        w = w == a ? b : a;
        std::string out;
        for (std::size_t i = 0; i < words.size(); ++i) out += (i ? "_" : "") + words[i];
        return out;
      }
  return "";
}

}  // namespace

std::vector<std::vector<double>> opposite_mistakes(const std::vector<std::string>& names) {
  std::vector<std::vector<double>> m(names.size(), std::vector<double>(names.size(), 0.0));
  for (std::size_t c = 0; c < names.size(); ++c) {
    const auto it = std::find(names.begin(), names.end(), opposite(names[c]));
    if (it != names.end() && it != names.begin() + static_cast<std::ptrdiff_t>(c))
      m[c][static_cast<std::size_t>(it - names.begin())] = 1.0;
  }
  return m;
}

}  // namespace irl::simulated
