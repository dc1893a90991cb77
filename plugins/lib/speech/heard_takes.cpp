// Saving and reading the heard takes; the format is in heard_takes.h.
#include "heard_takes.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include <fmt/format.h>

#include "irl/file_io.h"
#include "irl/hash.h"

namespace irl::speech {

namespace {

constexpr std::string_view kHeardMagic = "irl-speech-heard 1";
constexpr std::string_view kHeardChecksum = "checksum ";

/// The file's lines one by one, each failure naming the source and the line.
class HeardLines {
 public:
  HeardLines(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(fmt::format("{}:{}: {}", source_, number_, what));
  }
  /// The next line's text after "key ", which it must start with.
  std::string_view next(std::string_view key) {
    ++number_;
    if (pos_ >= text_.size()) fail(fmt::format("ends before '{}'", key));
    auto end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    const std::string_view line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    if (line.substr(0, key.size()) != key || (line.size() > key.size() && line[key.size()] != ' '))
      fail(fmt::format("expected '{}', got '{}'", key, line.substr(0, 40)));
    return line.size() > key.size() ? line.substr(key.size() + 1) : std::string_view();
  }
  int count(std::string_view text, int most) const {
    int n = -1;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec != std::errc() || end != text.data() + text.size() || n < 0 || n > most)
      fail(fmt::format("'{}' is not a count in [0, {}]", text, most));
    return n;
  }
  bool at_end() const { return pos_ >= text_.size(); }

 private:
  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

}  // namespace

std::string heard_takes_to_text(const std::vector<HeardTake>& takes,
                                const std::vector<std::string>& classes) {
  std::string out =
      fmt::format("{}\nclasses {}\ntakes {}\n", kHeardMagic, fmt::join(classes, " "), takes.size());
  for (const auto& t : takes) {
    if (t.label < 0 || static_cast<std::size_t>(t.label) >= classes.size() ||
        t.texts.size() != t.phonemes.size())
      throw std::logic_error(
          "heard_takes_to_text: a take without a class or with unmatched phonemes");
    out += fmt::format("take {} {} {}\n", classes[static_cast<std::size_t>(t.label)], t.recording,
                       t.texts.size());
    for (std::size_t h = 0; h < t.texts.size(); ++h)
      out += fmt::format("hyp {} | {}\n", arpabet_text(t.phonemes[h]), t.texts[h]);
  }
  return out + fmt::format("{}{:016x}\n", kHeardChecksum, fnv1a(out));
}

std::vector<HeardTake> heard_takes_from_text(std::string_view text, const std::string& source,
                                             const std::vector<std::string>& classes) {
  const auto mark = text.rfind(std::string("\n") + std::string(kHeardChecksum));
  if (mark == std::string_view::npos)
    throw std::invalid_argument(
        fmt::format("{}: no checksum line at the end: the file is truncated", source));
  const std::string_view body = text.substr(0, mark + 1);
  const std::string_view stored = text.substr(mark + 1 + kHeardChecksum.size());
  if (stored.size() != 17 || stored.back() != '\n' ||
      fmt::format("{:016x}", fnv1a(body)) != stored.substr(0, 16))
    throw std::invalid_argument(
        fmt::format("{}: checksum mismatch: the file was altered, damaged or truncated", source));

  HeardLines lines(body, source);
  if (const auto rest = lines.next(kHeardMagic); !rest.empty())
    lines.fail("unexpected text after the format line");
  if (lines.next("classes") != fmt::format("{}", fmt::join(classes, " ")))
    lines.fail(fmt::format("made for other classes than {}", fmt::join(classes, " ")));
  const int n = lines.count(lines.next("takes"), 1 << 24);
  std::vector<HeardTake> takes;
  for (int i = 0; i < n; ++i) {
    const std::vector<std::string> fields = split(lines.next("take"), ' ');
    if (fields.size() != 3) lines.fail("a take line is 'take CLASS HASH HYPOTHESES'");
    HeardTake t;
    const auto c = std::find(classes.begin(), classes.end(), fields[0]);
    if (c == classes.end()) lines.fail(fmt::format("'{}' is not one of the classes", fields[0]));
    t.label = static_cast<int>(c - classes.begin());
    t.recording = fields[1];
    const int hypotheses = lines.count(fields[2], 1000);
    for (int h = 0; h < hypotheses; ++h) {
      const std::string_view line = lines.next("hyp");
      // "hyp PHONEMES | TEXT"; a hypothesis without phonemes is "hyp  | TEXT".
      const auto bar = line.find(" | ");
      if (bar == std::string_view::npos) lines.fail("a hypothesis line is 'hyp PHONEMES | TEXT'");
      const auto phonemes = parse_arpabet(std::string(line.substr(0, bar)));
      if (!phonemes) lines.fail(fmt::format("'{}' are not ARPAbet phonemes", line.substr(0, bar)));
      const std::string_view said = line.substr(bar + 3);
      if (said.empty()) lines.fail("a hypothesis without its text");
      t.phonemes.push_back(*phonemes);
      t.texts.emplace_back(said);
    }
    takes.push_back(std::move(t));
  }
  if (!lines.at_end()) lines.fail("unexpected content before the checksum line");
  return takes;
}

}  // namespace irl::speech
