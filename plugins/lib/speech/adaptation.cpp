#include "adaptation.h"

#include <dlfcn.h>

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "irl/file_io.h"
#include "irl/hash.h"
#include "sentences.h"

namespace irl::speech {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kAdaptationMagic = "irl-speech-adaptation 1";
constexpr std::string_view kAdaptationChecksum = "checksum ";

/// The speech library's own file, so that what was learned is named by the code that
/// learned it: a rebuilt library learns again.
fs::path library_file() {
  Dl_info info{};
  static const int anchor = 0;
  if (dladdr(&anchor, &info) == 0 || info.dli_fname == nullptr) return {};
  return info.dli_fname;
}

}  // namespace

std::vector<std::string> adapt_choices(bool templates) {
  if (!templates) return {"none", "map", "mllr"};
  return {"none", "templates", "map", "mllr", "map+templates"};
}

AdaptMethod parse_adapt(const std::string& value) {
  AdaptMethod m;
  if (value == "none") return m;
  if (value == "templates" || value == "map+templates") m.templates = true;
  if (value == "map" || value == "map+templates") m.acoustic = AcousticMethod::map;
  if (value == "mllr") m.acoustic = AcousticMethod::mllr;
  if (!m.any())
    throw std::invalid_argument(
        fmt::format("adapt: '{}' is none of {}", value, fmt::join(adapt_choices(true), ", ")));
  return m;
}

bool adapts(const Params& params) { return parse_adapt(params.get_text("adapt")).any(); }

std::string adaptation_name(const std::string& plugin, const Params& params,
                            std::span<const Recording> recordings,
                            const std::vector<std::string>& classes) {
  Fnv1a h;
  h.update(plugin);
  for (const auto& [key, value] : params.values()) {
    if (key == "adapt_dir") continue;  // where it is kept, not what it is
    h.update("|" + key + "=" + to_text(value));
    if (const auto* text = std::get_if<std::string>(&value); text != nullptr && !text->empty()) {
      const fs::path file = find_config_file(*text);
      std::error_code ec;
      if (fs::exists(file, ec)) h.update(":" + file_hash(file));
    }
  }
  h.update(fmt::format("|classes={}", fmt::join(classes, ",")));
  for (const auto& r : recordings)
    if (!r.test) h.update(fmt::format("|{}:{}", file_hash(r.file), r.label));
  if (const fs::path self = library_file(); !self.empty()) h.update("|" + file_hash(self));
  std::string method = params.get_text("adapt");
  std::replace(method.begin(), method.end(), '+', '_');
  return fmt::format("{}-{}-{:016x}", plugin, method, h.value());
}

void seal_adaptation(const fs::path& folder, const std::vector<std::string>& files) {
  std::string text = std::string(kAdaptationMagic) + "\n";
  for (const auto& f : files) text += fmt::format("file {} {}\n", file_hash(folder / f), f);
  write_file_atomically(folder / "adaptation.txt",
                        text + fmt::format("{}{:016x}\n", kAdaptationChecksum, fnv1a(text)));
}

bool adaptation_intact(const fs::path& folder, std::string* problem) {
  const fs::path list = folder / "adaptation.txt";
  std::error_code ec;
  if (!fs::exists(list, ec)) {
    *problem = list.string() + ": missing";
    return false;
  }
  std::string text;
  try {
    text = read_file(list);
  } catch (const std::runtime_error& e) {
    *problem = e.what();
    return false;
  }
  const auto mark = text.rfind(std::string("\n") + std::string(kAdaptationChecksum));
  if (mark == std::string::npos ||
      text.substr(0, kAdaptationMagic.size() + 1) != std::string(kAdaptationMagic) + "\n" ||
      text.substr(mark + 1 + kAdaptationChecksum.size()) !=
          fmt::format("{:016x}\n", fnv1a(std::string_view(text).substr(0, mark + 1)))) {
    *problem = list.string() + ": checksum mismatch: altered, damaged or truncated";
    return false;
  }
  const std::vector<std::string> lines = split(
      std::string_view(text).substr(kAdaptationMagic.size() + 1, mark - kAdaptationMagic.size()),
      '\n');
  for (const auto& line : lines) {
    if (line.empty()) continue;
    const auto fields = split(line, ' ');
    if (fields.size() != 3 || fields[0] != "file") {
      *problem = list.string() + ": malformed line '" + line + "'";
      return false;
    }
    if (!fs::exists(folder / fields[2], ec) || file_hash(folder / fields[2]) != fields[1]) {
      *problem = (folder / fields[2]).string() + ": missing or changed";
      return false;
    }
  }
  return true;
}

}  // namespace irl::speech
