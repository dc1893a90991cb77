// A point's per-agent returns on disk (docs/experiments.md, "Output files"), in one of
// two formats:
//   returns.csv  a header "agent,1,2,...,E", then one row per agent: the agent and each
//                episode's return (shortest decimal that reads back to the same double);
//   returns.npy  NumPy's format 1.0: little-endian float32, shape (agents, episodes),
//                C order; numpy.load and pandas read it directly.
// Rows are written while the run goes on, as agents finish, each formatted on the
// thread that ran its agent, so that no text copy of the whole matrix is ever held.
#pragma once

#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "config/returns_format.h"

namespace irl {

/// A point folder's returns file, whichever format it holds; empty when it has none.
std::filesystem::path find_returns_file(const std::filesystem::path& point_dir);

/// Writes a returns file of `agents` rows of `episodes` returns. add() may be called
/// from any thread, in any order of agents; rows reach the file in agent order (a row
/// waits until the ones before it have come). I/O failures throw std::runtime_error
/// naming the file.
class ReturnsWriter {
 public:
  ReturnsWriter(std::filesystem::path file, ReturnsFormat format, int agents, int episodes);
  ~ReturnsWriter();
  ReturnsWriter(const ReturnsWriter&) = delete;
  ReturnsWriter& operator=(const ReturnsWriter&) = delete;

  /// Agent `agent`'s returns, one per episode.
  void add(int agent, std::span<const double> returns);
  /// Flushes and closes the file; throws unless every agent has been added.
  void close();

 private:
  void write(const std::string& bytes);

  std::filesystem::path file_;
  ReturnsFormat format_;
  int agents_, episodes_;
  std::FILE* out_ = nullptr;
  std::mutex mutex_;
  int next_ = 0;                        ///< the next agent to reach the file
  std::map<int, std::string> waiting_;  ///< formatted rows of later agents
};

/// Per agent, the mean of its returns over the last `window` of `episodes` episodes,
/// read from a returns file of either format; every value is checked (a finite number,
/// `episodes` per agent, at least one agent). A damaged file is an InputError naming
/// the file and the line (CSV) or the agent (NPY).
std::vector<double> window_means(const std::filesystem::path& file, int episodes, int window);

}  // namespace irl
