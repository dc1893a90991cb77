#include "feedback/recording_bank.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "util/errors.h"
#include "irl/hash.h"
#include "irl/rng.h"

namespace irl {

namespace fs = std::filesystem;

/// The fields of one CSV line; an unclosed quote returns nothing.
static std::optional<std::vector<std::string>> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  if (quoted) return std::nullopt;
  fields.push_back(field);
  return fields;
}

Bank read_bank(const fs::path& manifest, const std::vector<std::string>& classes) {
  std::ifstream in(manifest);
  if (!in) throw InputError(manifest.string() + ": cannot open the bank manifest");
  Bank bank;
  bank.manifest = manifest;
  bank.classes = classes;
  const std::vector<std::string> required{"path", "class", "speaker", "take", "split"};
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    const auto parsed = split_csv_line(line);
    if (!parsed)
      throw InputError(fmt::format("{}:{}: an unclosed quote", manifest.string(), number));
    const auto& fields = *parsed;
    if (!header) {
      header = true;
      for (std::size_t i = 0; i < required.size(); ++i)
        if (i >= fields.size() || fields[i] != required[i])
          throw InputError(fmt::format("{}:{}: the header must begin with {}; found '{}'",
                                       manifest.string(), number, fmt::join(required, ","), line));
      bank.annotation_names.assign(fields.begin() + 5, fields.end());
      continue;
    }
    auto fail = [&](const std::string& column, const std::string& what) {
      throw InputError(fmt::format("{}:{}: {}: {}", manifest.string(), number, column, what));
    };
    if (fields.size() != required.size() + bank.annotation_names.size())
      fail("row", fmt::format("{} fields, the header has {}", fields.size(),
                              required.size() + bank.annotation_names.size()));
    Recording r;
    r.file = manifest.parent_path() / fields[0];
    if (fields[0].empty()) fail("path", "empty");
    std::error_code file_error;
    // A recording is a file (WAV, skeleton CSV) or a folder (depth frames).
    if (!fs::exists(r.file, file_error))
      fail("path", fmt::format("'{}' does not exist{}", r.file.string(),
                               file_error ? " (" + file_error.message() + ")" : ""));
    const auto cls = std::find(classes.begin(), classes.end(), fields[1]);
    if (cls == classes.end() && fields[1] != kNoneClass) {
      const std::string hint = did_you_mean(fields[1], classes);
      fail("class", fmt::format("'{}' is no advice class{}; the classes are: {} (and none: no "
                                "advice)",
                                fields[1], hint.empty() ? "" : " (" + hint + ")",
                                fmt::join(classes, ", ")));
    }
    r.label = cls == classes.end() ? kNoLabel : static_cast<int>(cls - classes.begin());
    r.speaker = fields[2];
    auto [p, ec] = std::from_chars(fields[3].data(), fields[3].data() + fields[3].size(), r.take);
    if (ec != std::errc() || p != fields[3].data() + fields[3].size() || r.take < 0)
      fail("take", fmt::format("'{}' is not a non-negative integer", fields[3]));
    if (fields[4] != "train" && fields[4] != "test")
      fail("split", fmt::format("'{}', expected train or test", fields[4]));
    r.test = fields[4] == "test";
    bank.recordings.push_back(r);
    bank.annotations.emplace_back(fields.begin() + 5, fields.end());
  }
  if (!header) throw InputError(manifest.string() + ": empty manifest");

  if (bank.recordings.empty())
    throw InputError(manifest.string() + ": the manifest lists no recordings");
  return bank;
}

void redraw_split(Bank& bank, std::uint64_t seed) {
  std::vector<std::string> speakers;
  std::set<std::string> train;
  for (const auto& r : bank.recordings) {
    if (std::find(speakers.begin(), speakers.end(), r.speaker) == speakers.end())
      speakers.push_back(r.speaker);
    if (!r.test) train.insert(r.speaker);
  }
  if (train.empty() || train.size() == speakers.size()) return;
  Rng rng(seed);
  for (std::size_t i = speakers.size() - 1; i > 0; --i)  // Fisher-Yates
    std::swap(speakers[i], speakers[rng.below(static_cast<std::uint32_t>(i + 1))]);
  const std::set<std::string> drawn(speakers.begin(),
                                    speakers.begin() + static_cast<std::ptrdiff_t>(train.size()));
  for (auto& r : bank.recordings) r.test = drawn.count(r.speaker) == 0;
}

std::uint64_t split_seed(std::uint64_t experiment_seed, const Bank& bank, int replicate) {
  return derive_seed(experiment_seed, fnv1a(file_hash(bank.manifest)),
                     static_cast<std::uint64_t>(replicate));
}

}  // namespace irl
