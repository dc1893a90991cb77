#include "live/session_bank.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "irl/wav.h"
#include "live/page_message.h"
#include "results/results.h"

namespace irl::live {

namespace fs = std::filesystem;

namespace {

constexpr const char* kHeader = "path,class,speaker,take,split,recognized,confidence";

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

}  // namespace

SessionBank::SessionBank(fs::path dir, std::string speaker, std::vector<std::string> classes,
                         BankLayout layout)
    : dir_(std::move(dir)),
      layout_(std::move(layout)),
      speaker_(std::move(speaker)),
      classes_(std::move(classes)) {
  fs::create_directories(dir_ / layout_.folder);
  // A resumed session: the files are the utterances; the manifest says what they meant.
  std::map<std::string, Entry> listed;
  std::ifstream in(dir_ / layout_.manifest);
  std::string line;
  if (in && std::getline(in, line) && line == kHeader) {
    while (std::getline(in, line)) {
      const auto f = split_csv(line);
      if (f.size() != 7) continue;
      Entry e;
      e.path = f[0];
      for (std::size_t c = 0; c < classes_.size(); ++c) {
        if (classes_[c] == f[1]) e.label = static_cast<int>(c);
        if (classes_[c] == f[5]) e.heard.label = static_cast<int>(c);
      }
      e.heard.confidence = std::strtod(f[6].c_str(), nullptr);
      e.train = f[4] == "train";
      e.corrected = e.train || e.label != e.heard.label;
      listed[e.path] = e;
    }
  }
  for (int n = 1;; ++n) {
    const std::string path = fmt::format("{}/{:04d}.{}", layout_.folder, n, layout_.extension);
    if (!fs::exists(dir_ / path)) break;
    auto it = listed.find(path);
    Entry e = it != listed.end() ? it->second : Entry{};
    e.path = path;
    entries_.push_back(e);
  }
}

int SessionBank::add(std::span<const unsigned char> wav, fs::path& file) {
  const auto samples = parse_wav(wav, "the recording");
  if (samples.empty()) throw std::invalid_argument("the recording holds no samples");
  const double seconds = static_cast<double>(samples.size()) / kWavSampleRate;
  if (seconds > kMaxUtteranceSeconds)
    throw std::invalid_argument(fmt::format("the recording lasts {:.1f} s; at most {:.0f} s",
                                            seconds, kMaxUtteranceSeconds));
  admit();
  return add_file(
      [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(wav.data()),
                  static_cast<std::streamsize>(wav.size()));
        if (!out) throw std::runtime_error(fmt::format("{}: cannot write", tmp.string()));
      },
      file);
}

void SessionBank::admit() {
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  tokens_ = std::min(kUtteranceBurst,
                     tokens_ + kUtterancesPerSecond *
                                   std::chrono::duration<double>(now - refilled_).count());
  refilled_ = now;
  if (tokens_ < 1)
    throw std::invalid_argument(fmt::format(
        "more recordings than a person speaks: at most {:.0f} at once, then {:.0f} a second; "
        "this one was not stored",
        kUtteranceBurst, kUtterancesPerSecond));
  tokens_ -= 1;
}

int SessionBank::add_file(const std::function<void(const fs::path&)>& write, fs::path& file) {
  std::lock_guard lock(mutex_);
  const int n = static_cast<int>(entries_.size()) + 1;
  Entry e;
  e.path = fmt::format("{}/{:04d}.{}", layout_.folder, n, layout_.extension);
  file = dir_ / e.path;
  const fs::path tmp = file.string() + ".tmp";
  write(tmp);
  fs::rename(tmp, file);
  entries_.push_back(e);
  return n;
}

void SessionBank::recognized(int utterance, const Prediction& p) {
  std::lock_guard lock(mutex_);
  if (utterance < 1 || utterance > static_cast<int>(entries_.size())) return;
  Entry& e = entries_[static_cast<std::size_t>(utterance - 1)];
  e.heard = p;
  if (!e.corrected) e.label = p.label;
  write_manifest();
}

bool SessionBank::correct(int utterance, int label) {
  std::lock_guard lock(mutex_);
  if (utterance < 1 || utterance > static_cast<int>(entries_.size())) return false;
  Entry& e = entries_[static_cast<std::size_t>(utterance - 1)];
  e.label = label;
  e.corrected = true;
  write_manifest();
  return true;
}

std::vector<SessionBank::Recording> SessionBank::recordings() const {
  std::lock_guard lock(mutex_);
  std::vector<Recording> out;
  out.reserve(entries_.size());
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    out.push_back({static_cast<int>(i) + 1, e.heard, e.label, e.corrected, e.train});
  }
  return out;
}

int SessionBank::enrol(int id, int label) {
  std::lock_guard lock(mutex_);
  if (id < 1 || id > static_cast<int>(entries_.size()) || label < 0 ||
      label >= static_cast<int>(classes_.size()))
    return 0;
  Entry& e = entries_[static_cast<std::size_t>(id - 1)];
  e.label = label;
  e.corrected = true;
  e.train = true;
  write_manifest();
  return static_cast<int>(std::count_if(entries_.begin(), entries_.end(), [&](const Entry& x) {
    return x.train && x.label == label;
  }));
}

std::vector<irl::Recording> SessionBank::train_takes() const {
  std::lock_guard lock(mutex_);
  std::vector<irl::Recording> out;
  std::vector<int> takes(classes_.size(), 0);
  for (const Entry& e : entries_) {
    if (!e.train || e.label < 0) continue;
    out.push_back({dir_ / e.path, e.label, speaker_, takes[static_cast<std::size_t>(e.label)]++, false});
  }
  return out;
}

int SessionBank::size() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(entries_.size());
}

void SessionBank::write_manifest() const {
  std::string text = std::string(kHeader) + "\n";
  // Takes counted per class and split, from 0 as the banks' tools count them.
  std::vector<int> train(classes_.size(), 0), test(classes_.size(), 0);
  for (const auto& e : entries_) {
    if (e.label < 0) continue;
    const auto c = static_cast<std::size_t>(e.label);
    text += fmt::format("{},{},{},{},{},{},{:.6f}\n", e.path, classes_[c], speaker_,
                        e.train ? train[c]++ : test[c]++, e.train ? "train" : "test",
                        e.heard.label >= 0 ? classes_[static_cast<std::size_t>(e.heard.label)]
                                           : "none",
                        e.heard.confidence);
  }
  write_file_atomically(dir_ / layout_.manifest, text);
}

}  // namespace irl::live
