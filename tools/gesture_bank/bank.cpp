#include "bank.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <exception>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "depth_renderer.h"
#include "random.h"
#include "synthetic_trainer.h"

namespace irl::gesture::synth {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kManifestHeader =
    "path,class,speaker,take,split,handedness,subject_height,arm_length,amplitude,tempo,frames,"
    "gesture_begin,gesture_end,tracker_noise_m,hand_lost_frames";

/// The file that marks a folder as a bank this tool wrote, and its first line.
constexpr std::string_view kBankFile = "bank.yaml";
constexpr std::string_view kBankMark = "# written by irl_make_gesture_bank";

bool is_gesture_bank(const fs::path& folder) {
  std::ifstream in(folder / kBankFile);
  std::string line;
  return std::getline(in, line) && line.starts_with(kBankMark);
}

/// The output folder as an absolute path without a trailing separator.
fs::path target_of(const fs::path& out) {
  fs::path target = fs::absolute(out).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  return target;
}

struct Job {
  int subject, take;
  Gesture gesture;
};

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out.flush()) throw std::runtime_error(file.string() + ": write failed");
}

/// The two columns a bank at a level other than default adds.
constexpr std::string_view kLevelColumns = ",occluded_frames,difficulty";

/// One recording's manifest row after its path and class; `level`: the level's
/// columns, or none (nullptr).
std::string annotations(const Take& t, bool test, const Difficulty* level) {
  int lost = 0;
  for (const auto& [first, last] : t.errors.hand_losses) lost += last - first;
  std::string tail;
  if (level != nullptr) {
    int occluded = 0;
    for (const Occlusion& o : t.errors.occlusions) occluded += o.last - o.first;
    tail = fmt::format(",{},{}", occluded, level->name);
  }
  return fmt::format("{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{},{:.4f},{}", t.subject.id,
                     t.take, test ? "test" : "train", t.subject.left_handed ? "left" : "right",
                     t.subject.height, t.subject.arm_length(), t.subject.amplitude, t.tempo,
                     t.tracked.frames.size(), t.gesture_begin, t.gesture_end, t.errors.noise_rms,
                     lost) +
         tail;
}

DepthRenderOptions depth_options(const Take& t, std::uint64_t seed) {
  DepthRenderOptions o;
  // The body model's radii are an adult of 1.75 m's; scale them to the subject.
  const double k = t.subject.height / 1.75;
  for (double* r : {&o.body.head, &o.body.neck, &o.body.trunk, &o.body.upper_arm, &o.body.forearm,
                    &o.body.hand, &o.body.thigh, &o.body.shin, &o.body.foot})
    *r *= k;
  o.seed =
      derive_seed(seed, static_cast<std::uint64_t>(t.subject.index),
                  static_cast<std::uint64_t>(t.gesture) + 100, static_cast<std::uint64_t>(t.take));
  return o;
}

/// Temporary folders of earlier runs into `target` that were killed outright.
void remove_abandoned(const fs::path& target) {
  const std::string prefix = "." + target.filename().string() + ".tmp-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH)
      fs::remove_all(entry.path(), ec);
  }
}

/// Runs `work(i)` for i in [0, n) on `threads` threads; the first exception stops the
/// others and is rethrown.
void parallel_for(int n, int threads, const std::function<void(int)>& work) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    while (!failed) {
      const int i = next++;
      if (i >= n) break;
      try {
        work(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, n); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

std::string recording_name(const std::string& subject, Gesture gesture, int take) {
  return fmt::format("{}_{}_{}", subject, motion_name(gesture), take);
}

std::vector<std::string> check_bank_options(const BankOptions& o) {
  std::vector<std::string> problems;
  if (o.subjects < 1 || o.subjects > 100)
    problems.push_back(fmt::format("--subjects {} is not in [1, 100]", o.subjects));
  else if (o.train_subjects < 0 || o.train_subjects >= o.subjects)
    problems.push_back(
        fmt::format("--train-subjects {} must be in [0, {}], leaving at least one test subject",
                    o.train_subjects, o.subjects - 1));
  if (o.takes < 1 || o.takes > 100)
    problems.push_back(fmt::format("--takes {} is not in [1, 100]", o.takes));
  if (o.classes.empty()) problems.push_back("--classes names no class");
  if (o.none_takes < 0 || o.none_takes > 100)
    problems.push_back(fmt::format("--none {} is not in [0, 100]", o.none_takes));
  if (o.none_takes > 0 && o.none_motions.empty()) problems.push_back("--none-motions names none");
  for (Gesture g : o.none_motions)
    if (is_command(g))
      problems.push_back(fmt::format("--none-motions: '{}' is an advice class", motion_name(g)));
  if (o.threads < 1 || o.threads > 256)
    problems.push_back(fmt::format("--threads {} is not in [1, 256]", o.threads));
  if (o.out.empty()) problems.push_back("--out is empty");
  if (o.difficulty != kMixed && find_difficulty(o.difficulty) == nullptr)
    problems.push_back(fmt::format("--difficulty '{}' is no level; the levels are: {}",
                                   o.difficulty, difficulty_names()));
  if (!o.out.empty()) {
    const fs::path target = target_of(o.out);
    std::error_code ec;
    if (fs::exists(target, ec)) {
      if (!fs::is_directory(target, ec))
        problems.push_back(fmt::format("--out {}: exists and is not a folder", o.out.string()));
      else if (!fs::is_empty(target, ec) && !is_gesture_bank(target))
        problems.push_back(
            fmt::format("--out {}: a folder that is neither empty nor a gesture bank (no {} "
                        "written by this tool); not replacing it",
                        o.out.string(), kBankFile));
    }
  }
  return problems;
}

/// bank.yaml's lines for the motions of none, if any.
static std::string none_yaml(const BankOptions& o) {
  if (o.none_takes == 0) return "";
  std::string motions;
  for (Gesture g : o.none_motions) motions += (motions.empty() ? "" : ", ") + std::string(motion_name(g));
  return fmt::format("none_takes: {}\nnone_motions: [{}]\n", o.none_takes, motions);
}

BankSummary write_bank(const BankOptions& o, const std::function<void(int, int)>& progress) {
  if (const auto problems = check_bank_options(o); !problems.empty())
    throw std::invalid_argument(problems.front());
  const fs::path target = target_of(o.out);
  const std::string stem = target.filename().string();
  const fs::path tmp = target.parent_path() / fmt::format(".{}.tmp-{}", stem, ::getpid());
  const fs::path old = target.parent_path() / fmt::format(".{}.old-{}", stem, ::getpid());
  fs::create_directories(target.parent_path());
  remove_abandoned(target);
  fs::remove_all(tmp);
  fs::create_directories(tmp / "skeleton");
  if (o.depth) fs::create_directories(tmp / "depth");

  // A subject as it is at each level: the same draws, spread as the level says.
  std::vector<std::vector<Subject>> subjects(kDifficulties.size());
  for (std::size_t l = 0; l < kDifficulties.size(); ++l)
    for (int k = 0; k < o.subjects; ++k)
      subjects[l].push_back(make_subject(o.seed, k, kDifficulties[l]));
  const bool level_columns = o.difficulty != kDefaultDifficulty.name;
  std::vector<Job> jobs;
  for (int k = 0; k < o.subjects; ++k) {
    for (Gesture g : o.classes)
      for (int take = 0; take < o.takes; ++take) jobs.push_back({k, take, g});
    for (Gesture g : o.none_motions)
      for (int take = 0; take < o.none_takes; ++take) jobs.push_back({k, take, g});
  }

  const int total = static_cast<int>(jobs.size());
  std::vector<std::string> rows(jobs.size());
  std::vector<int> frames(jobs.size());
  std::mutex progress_mutex;
  int done = 0;
  try {
    parallel_for(total, o.threads, [&](int i) {
      if (o.cancel != nullptr && *o.cancel) throw std::runtime_error("interrupted");
      const Job& job = jobs[i];
      const Difficulty& level = difficulty_of(o.difficulty, job.subject, job.take);
      TakeOptions take_options;
      take_options.difficulty = &level;
      const Take take =
          synthesise_take(o.seed, subjects[static_cast<std::size_t>(&level - kDifficulties.data())]
                                          [static_cast<std::size_t>(job.subject)],
                          job.gesture, job.take, take_options);
      const std::string name = recording_name(take.subject.id, job.gesture, job.take);
      write_skeleton_csv(tmp / "skeleton" / (name + ".csv"), take.tracked);
      if (o.depth)
        write_depth_recording(tmp / "depth" / name,
                              render_depth_recording(take.body, depth_options(take, o.seed)));
      rows[i] = fmt::format("{},{},", name, class_name(job.gesture)) +
                annotations(take, job.subject >= o.train_subjects, level_columns ? &level : nullptr);
      frames[i] = static_cast<int>(take.tracked.frames.size());
      const std::lock_guard lock(progress_mutex);
      ++done;
      if (progress) progress(done, total);
    });
    std::string manifest =
        std::string(kManifestHeader) + std::string(level_columns ? kLevelColumns : "") + '\n';
    std::string depth_manifest = manifest;
    for (const std::string& row : rows) {
      manifest +=
          "skeleton/" + row.substr(0, row.find(',')) + ".csv" + row.substr(row.find(',')) + '\n';
      depth_manifest += "depth/" + row + '\n';
    }
    write_text(tmp / "manifest.csv", manifest);
    if (o.depth) write_text(tmp / "manifest_depth.csv", depth_manifest);
    std::string classes;
    for (Gesture g : o.classes)
      classes += (classes.empty() ? "" : ", ") + std::string(kGestureNames[static_cast<int>(g)]);
    write_text(
        tmp / kBankFile,
        fmt::format("{} (tools/make_gesture_bank)\n"
                    "seed: {}\nsubjects: {}\ntrain_subjects: {}\ntakes: {}\n"
                    "classes: [{}]\ndepth: {}\n{}{}",
                    kBankMark, o.seed, o.subjects, o.train_subjects, o.takes, classes, o.depth,
                    level_columns ? fmt::format("difficulty: {}\n", o.difficulty) : "",
                    none_yaml(o)));
    // Set an earlier bank aside, move the new one in, and only then drop the old one.
    const bool replacing = fs::exists(target);
    if (replacing) fs::rename(target, old);
    try {
      fs::rename(tmp, target);
    } catch (...) {
      if (replacing) fs::rename(old, target);
      throw;
    }
    if (replacing) fs::remove_all(old);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }
  BankSummary summary;
  summary.recordings = total;
  for (int i = 0; i < total; ++i) {
    summary.frames += frames[i];
    if (jobs[i].subject >= o.train_subjects) ++summary.test_recordings;
  }
  return summary;
}

}  // namespace irl::gesture::synth
