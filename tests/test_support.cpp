#include "test_support.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

namespace irl::test {

namespace fs = std::filesystem;

const Registry& built_plugins() {
  static const Registry registry = Registry::load({fs::path(IRL_BUILD_PLUGIN_DIR)});
  return registry;
}

fs::path temp_dir(const std::string& name) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() / ("irl-test-" + std::to_string(getpid()) + "-" +
                                                    std::to_string(counter++) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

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
