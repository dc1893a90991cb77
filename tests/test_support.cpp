#include "test_support.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

#include <gtest/gtest.h>

#include <sys/wait.h>

namespace irl::test {

namespace fs = std::filesystem;

const Registry& built_plugins() {
  static const Registry registry = Registry::load({fs::path(IRL_BUILD_PLUGIN_DIR)});
  return registry;
}

std::string known(Kind kind) {
  std::string out;
  for (const auto& n : built_plugins().names(kind)) out += (out.empty() ? "" : ", ") + n;
  return out;
}

namespace {

/// The temporary folders that temp_dir made, each owned by what was running when it was
/// made: a test (removed when the test ends), a test suite's set-up (removed when the
/// suite ends) or the program (removed when it ends). A failed test's folders are kept
/// only when IRL_KEEP_TEST_DIRS is set, and the test says where they are.
class TempDirOwner final : public ::testing::EmptyTestEventListener {
 public:
  static TempDirOwner& instance() {
    // Owned by googletest's listener list, which deletes it when the program ends.
    static TempDirOwner* owner = [] {
      auto* o = new TempDirOwner;
      ::testing::UnitTest::GetInstance()->listeners().Append(o);
      return o;
    }();
    return *owner;
  }

  void add(const fs::path& dir, bool shared) {
    const auto* unit = ::testing::UnitTest::GetInstance();
    std::lock_guard lock(mutex_);
    (shared                                  ? program_
     : unit->current_test_info() != nullptr  ? test_
     : unit->current_test_suite() != nullptr ? suite_
                                             : program_)
        .push_back(dir);
  }

  void OnTestEnd(const ::testing::TestInfo& info) override {
    const bool keep = info.result()->Failed() && std::getenv("IRL_KEEP_TEST_DIRS") != nullptr;
    remove(test_, keep);
  }
  void OnTestSuiteEnd(const ::testing::TestSuite& suite) override {
    remove(suite_, suite.Failed() && std::getenv("IRL_KEEP_TEST_DIRS") != nullptr);
  }
  void OnTestProgramEnd(const ::testing::UnitTest&) override {
    remove(test_, false);
    remove(suite_, false);
    remove(program_, false);
  }

 private:
  void remove(std::vector<fs::path>& dirs, bool keep) {
    std::vector<fs::path> owned;
    {
      std::lock_guard lock(mutex_);
      owned.swap(dirs);
    }
    for (const auto& d : owned) {
      if (keep) {
        std::printf("kept for IRL_KEEP_TEST_DIRS: %s\n", d.c_str());
        continue;
      }
      std::error_code ec;
      fs::remove_all(d, ec);
    }
  }

  std::mutex mutex_;
  std::vector<fs::path> test_, suite_, program_;
};

// Registered before main runs, so that every test's folders have their owner.
[[maybe_unused]] const bool kTempDirOwnerRegistered = (TempDirOwner::instance(), true);

}  // namespace

static fs::path make_temp_dir(const std::string& name, bool shared) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() / ("irl-test-" + std::to_string(getpid()) + "-" +
                                                    std::to_string(counter++) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  TempDirOwner::instance().add(dir, shared);
  return dir;
}

fs::path temp_dir(const std::string& name) { return make_temp_dir(name, false); }

fs::path shared_temp_dir(const std::string& name) { return make_temp_dir(name, true); }

static std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Run run_irl(const std::vector<std::string>& args, const fs::path& cwd) {
  const fs::path dir = cwd.empty() ? temp_dir("cwd") : cwd;
  const fs::path out = temp_dir("out");
  std::string command = "cd " + quote(dir.string()) + " && " + quote(IRL_EXE);
  for (const auto& a : args) command += " " + quote(a);
  command += " > " + quote((out / "stdout").string()) + " 2> " + quote((out / "stderr").string());
  const int raw = std::system(command.c_str());
  Run run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  run.out = read_file(out / "stdout");
  run.err = read_file(out / "stderr");
  fs::remove_all(out);
  return run;
}

void write_file(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path source_path(const std::string& relative) { return fs::path(IRL_SOURCE_DIR) / relative; }

}  // namespace irl::test

namespace irl::test {

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(file));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    std::string f;
    while (std::getline(l, f, ',')) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

static std::size_t column_index(const std::vector<std::vector<std::string>>& rows,
                                const std::string& name) {
  if (rows.empty()) throw std::runtime_error("empty CSV");
  const auto& header = rows[0];
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error("no column " + name);
  return static_cast<std::size_t>(it - header.begin());
}

std::vector<double> csv_column(const std::filesystem::path& file, const std::string& name) {
  const auto rows = read_csv(file);
  const std::size_t c = column_index(rows, name);
  std::vector<double> values;
  for (std::size_t r = 1; r < rows.size(); ++r) values.push_back(std::stod(rows[r].at(c)));
  return values;
}

double csv_value(const std::filesystem::path& file, const std::string& row,
                 const std::string& name) {
  const auto rows = read_csv(file);
  const std::size_t c = column_index(rows, name);
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (rows[r].at(0) == row) return std::stod(rows[r].at(c));
  throw std::runtime_error("no row " + row + " in " + file.string());
}

std::string stable_metadata(const std::filesystem::path& file) {
  std::istringstream in(read_file(file));
  std::string line, kept;
  while (std::getline(in, line)) {
    bool skip = false;
    for (const char* k : {"host:", "threads:", "seconds:", "steps_per_second:"})
      skip = skip || line.rfind(k, 0) == 0;
    if (!skip) kept += line + "\n";
  }
  return kept;
}

}  // namespace irl::test
