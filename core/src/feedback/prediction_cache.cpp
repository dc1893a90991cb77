#include "feedback/prediction_cache.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "config/instantiate.h"
#include "irl/file_io.h"
#include "irl/hash.h"
#include "registry/plugin_code.h"
#include "util/progress_line.h"
#include "util/threads.h"

namespace irl {

namespace {

/// The calling thread's CPU time: unlike wall time, it does not grow when other
/// processes share the cores.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

namespace fs = std::filesystem;

namespace {

// A prediction a recogniser may give: a known class and a finite confidence in [0, 1].
bool valid(const Prediction& p, std::size_t classes) {
  if (!std::isfinite(p.confidence) || p.confidence < 0 || p.confidence > 1) return false;
  if (p.label == kNoLabel) return p.confidence == 0;
  return p.label >= 0 && static_cast<std::size_t>(p.label) < classes;
}

// What a file contributes to a cache key: the content of a regular file, or of every
// file under a folder (model files), or nothing when the text names no file.
void hash_named_files(Fnv1a& h, const std::string& value) {
  if (value.empty()) return;  // names no file (else: the whole source tree, below)
  std::error_code ec;
  fs::path p(value);
  if (!p.is_absolute() && !fs::exists(p, ec)) p = fs::path(IRL_SOURCE_DIR) / p;
  if (fs::exists(p, ec)) h.update("|" + file_hash(p));
}

std::string cache_key(const PluginChoice& recognizer, const Bank& bank) {
  Fnv1a h;
  const Descriptor& d = recognizer.descriptor();
  // The plugin's code (with the project's libraries it needs), its parameters and the
  // content of the files they name (sentence list, model), so that a changed file is
  // never answered from the cache.
  h.update(d.name + "|" + d.version + "|" + plugin_code_hash(*recognizer.entry));
  for (const auto& [k, v] : recognizer.params.values()) {
    const auto spec = std::find_if(d.params.begin(), d.params.end(),
                                   [&name = k](const ParamSpec& p) { return p.name == name; });
    if (spec != d.params.end() && spec->output) continue;
    h.update("|" + k + "=" + to_text(v));
    if (std::holds_alternative<std::string>(v)) hash_named_files(h, std::get<std::string>(v));
  }
  for (const auto& c : bank.classes) h.update("|" + c);
  // What the recogniser trains on is part of what it predicts, if it trains.
  if (d.trains_with != nullptr ? d.trains_with(recognizer.params) : d.trains)
    for (const auto& r : bank.recordings)
      if (!r.test) h.update("|" + file_hash(r.file) + ":" + std::to_string(r.label));
  return fmt::format("{}-{:016x}", d.name, h.value());
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == '\t' || c == '\n' || c == '\r') ? ' ' : c;
  return out;
}

}  // namespace

// Cache file: a header line "# irl prediction cache v2 checksum <FNV-1a 64 of the rest,
// hex>", then one line per recording, tab-separated: content hash, label, confidence,
// detail. A file that fails its checksum or holds any malformed line is damaged as a
// whole: none of its entries is used (all are recomputed and the file rewritten).
constexpr std::string_view kCacheHeader = "# irl prediction cache v2 checksum ";

std::map<std::string, Recognition> read_prediction_cache(const fs::path& file, std::size_t classes,
                                                         std::string* problem) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  auto damaged = [&](const std::string& what) {
    if (problem != nullptr) *problem = what;
    return std::map<std::string, Recognition>{};
  };
  const std::size_t eol = text.find('\n');
  if (!text.starts_with(kCacheHeader) || eol == std::string::npos)
    return damaged("no '# irl prediction cache v2' header: an older or damaged cache");
  const std::string_view stored =
      std::string_view(text).substr(kCacheHeader.size(), eol - kCacheHeader.size());
  const std::string_view body = std::string_view(text).substr(eol + 1);
  if (stored != fmt::format("{:016x}", fnv1a(body)))
    return damaged("checksum mismatch: the file was altered, damaged or truncated");
  std::map<std::string, Recognition> entries;
  std::size_t start = 0;
  for (int number = 2; start < body.size(); ++number) {
    const std::size_t end = body.find('\n', start);
    if (end == std::string_view::npos) return damaged(fmt::format("line {}: no line end", number));
    const std::string line(body.substr(start, end - start));
    start = end + 1;
    std::vector<std::string> f;
    std::size_t from = 0;
    for (int i = 0; i < 3; ++i) {
      const std::size_t tab = line.find('\t', from);
      if (tab == std::string::npos) break;
      f.push_back(line.substr(from, tab - from));
      from = tab + 1;
    }
    Recognition r;
    if (f.size() == 3) r.detail = line.substr(from);
    if (f.size() != 3 || f[0].empty() || r.detail.find_first_of("\t\r") != std::string::npos)
      return damaged(fmt::format("line {}: expected hash, label, confidence and detail", number));
    auto [p1, e1] = std::from_chars(f[1].data(), f[1].data() + f[1].size(), r.prediction.label);
    auto [p2, e2] =
        std::from_chars(f[2].data(), f[2].data() + f[2].size(), r.prediction.confidence);
    if (e1 != std::errc() || e2 != std::errc() || p1 != f[1].data() + f[1].size() ||
        p2 != f[2].data() + f[2].size() || !valid(r.prediction, classes))
      return damaged(fmt::format("line {}: '{}' '{}' is no label with a confidence in [0, 1]",
                                 number, f[1], f[2]));
    if (!entries.emplace(f[0], r).second)
      return damaged(fmt::format("line {}: recording {} listed twice", number, f[0]));
  }
  return entries;
}

std::vector<Recognition> bank_predictions(const PluginChoice& recognizer, const Environment& env,
                                          const Bank& bank, const std::vector<std::size_t>& which,
                                          int threads, const fs::path& cache_dir, bool progress,
                                          CacheStats* stats) {
  const fs::path file =
      cache_dir.empty() ? fs::path() : cache_dir / (cache_key(recognizer, bank) + ".tsv");
  std::string problem;
  std::map<std::string, Recognition> cache =
      file.empty() ? decltype(cache){} : read_prediction_cache(file, bank.classes.size(), &problem);
  if (!problem.empty())
    fmt::print(stderr,
               "[irl] warning: {}: damaged prediction cache ({}); none of it is used: every "
               "prediction is recomputed and the file rewritten\n",
               file.string(), problem);
  std::vector<std::string> hashes;
  std::vector<std::size_t> todo;
  std::vector<Recognition> out(which.size());
  for (std::size_t k = 0; k < which.size(); ++k) {
    hashes.push_back(file_hash(bank.recordings[which[k]].file));
    auto it = cache.find(hashes.back());
    if (it != cache.end())
      out[k] = it->second;
    else
      todo.push_back(k);
  }
  CacheStats s;
  s.cached = which.size() - todo.size();
  s.computed = todo.size();
  if (!todo.empty()) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<Recording> training;
    for (const auto& r : bank.recordings)
      if (!r.test) training.push_back(r);
    const int workers = std::min<int>(resolve_threads(threads), static_cast<int>(todo.size()));
    std::atomic<std::size_t> next{0}, done{0};
    std::exception_ptr failure;
    std::mutex mutex;
    double slowest_create = 0, cpu = 0;
    auto create = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      auto instance = instantiate<Recognizer>(recognizer, &env, 0);
      instance->train(training);
      const double created =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard lock(mutex);
      slowest_create = std::max(slowest_create, created);
      return instance;
    };
    // The first instance is trained before the others start, so that a recogniser
    // which saves what it learned (the gesture networks) trains once and the other
    // threads load its file.
    std::unique_ptr<Recognizer> first;
    try {
      first = create();
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
    std::atomic<bool> first_taken{false};
    auto work = [&] {
      try {
        auto instance = first_taken.exchange(true) ? create() : std::move(first);
        double busy = 0;
        for (std::size_t i = next++; i < todo.size(); i = next++) {
          const Recording& recording = bank.recordings[which[todo[i]]];
          const fs::path& f = recording.file;
          const double c0 = thread_cpu_seconds();
          out[todo[i]] = instance->recognize_recording(recording);
          busy += thread_cpu_seconds() - c0;
          if (!valid(out[todo[i]].prediction, bank.classes.size()))
            throw std::runtime_error(fmt::format(
                "{}: recogniser '{}' returned label {} with confidence {}, not a class with a "
                "confidence in [0, 1]",
                f.string(), recognizer.descriptor().name, out[todo[i]].prediction.label,
                out[todo[i]].prediction.confidence));
          ++done;
        }
        std::lock_guard lock(mutex);
        cpu += busy;
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = todo.size();
      }
    };
    {
      // In place on a terminal, a line every few seconds in a log (progress_line.h).
      const ProgressLine shown(
          [&] {
            return fmt::format("[irl] {}: {}/{} recordings recognised",
                               recognizer.descriptor().name, done.load(), todo.size());
          },
          !progress);
      run_on_threads(workers, work);
    }
    if (failure) {
      try {
        std::rethrow_exception(failure);
      } catch (const std::invalid_argument& e) {
        throw InputError(e.what());
      }
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    s.create_seconds = slowest_create;
    s.cpu_seconds = cpu;
    if (!file.empty()) {
      for (std::size_t k : todo) cache[hashes[k]] = out[k];
      std::string body;
      for (const auto& [hash, r] : cache)
        body += fmt::format("{}\t{}\t{}\t{}\n", hash, r.prediction.label, r.prediction.confidence,
                            escape(r.detail));
      write_file_atomically(file, fmt::format("{}{:016x}\n", kCacheHeader, fnv1a(body)) + body);
    }
  }
  if (stats != nullptr) *stats = s;
  return out;
}

}  // namespace irl
