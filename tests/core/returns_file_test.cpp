// Returns files: rows reach the file in agent order whatever order agents finish in,
// both formats read back to the window means, and damaged files are refused with the
// file and line or agent named.
#include "results/returns_file.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>
#include <thread>

#include "util/errors.h"
#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

std::string error_of(const fs::path& file, int episodes, int window) {
  try {
    window_means(file, episodes, window);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReturnsFile, CsvRowsComeInAgentOrderWhateverOrderAgentsFinish) {
  const fs::path file = test::temp_dir("returns_csv") / "returns.csv";
  ReturnsWriter w(file, ReturnsFormat::csv, 3, 2);
  const double a0[] = {0.5, -1}, a1[] = {0.1, 0.25}, a2[] = {3, 1e-7};
  w.add(2, a2);
  w.add(1, a1);
  w.add(0, a0);
  w.close();
  EXPECT_EQ(test::read_file(file), "agent,1,2\n0,0.5,-1\n1,0.1,0.25\n2,3,1e-07\n");
  const auto means = window_means(file, 2, 1);
  ASSERT_EQ(means.size(), 3u);
  EXPECT_EQ(means[0], -1);
  EXPECT_EQ(means[1], 0.25);
  EXPECT_EQ(means[2], 1e-7);
  EXPECT_EQ(window_means(file, 2, 2)[1], (0.1 + 0.25) / 2);
}

TEST(ReturnsFile, NpyIsNumpysFormatWithFloat32RowsAndAlignedData) {
  const fs::path file = test::temp_dir("returns_npy") / "returns.npy";
  ReturnsWriter w(file, ReturnsFormat::npy, 2, 3);
  const double a0[] = {0.1, 0.2, 0.3}, a1[] = {-1, 0.86, 2};
  w.add(1, a1);
  w.add(0, a0);
  w.close();
  const std::string bytes = test::read_file(file);
  ASSERT_GE(bytes.size(), 10u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header = static_cast<unsigned char>(bytes[8]) |
                             static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8;
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_EQ(bytes[10 + header - 1], '\n');
  EXPECT_NE(bytes.find("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }"),
            std::string::npos);
  ASSERT_EQ(bytes.size(), 10 + header + 6 * 4);
  float values[6];
  std::memcpy(values, bytes.data() + 10 + header, sizeof values);
  EXPECT_EQ(values[0], 0.1f);
  EXPECT_EQ(values[3], -1.0f);
  EXPECT_EQ(values[4], 0.86f);
  const auto means = window_means(file, 3, 2);
  ASSERT_EQ(means.size(), 2u);
  EXPECT_DOUBLE_EQ(means[0], (static_cast<double>(0.2f) + static_cast<double>(0.3f)) / 2);
  EXPECT_DOUBLE_EQ(means[1], (static_cast<double>(0.86f) + 2) / 2);
}

TEST(ReturnsFile, ManyThreadsAddingAtOnceGiveEveryRowOnceInOrder) {
  const fs::path file = test::temp_dir("returns_threads") / "returns.csv";
  constexpr int kAgents = 200;
  ReturnsWriter w(file, ReturnsFormat::csv, kAgents, 1);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int a = kAgents - 1 - t; a >= 0; a -= 4) {
        const double r[] = {static_cast<double>(a)};
        w.add(a, r);
      }
    });
  for (auto& t : threads) t.join();
  w.close();
  const auto rows = test::read_csv(file);
  ASSERT_EQ(rows.size(), kAgents + 1u);
  for (int a = 0; a < kAgents; ++a) {
    EXPECT_EQ(rows[a + 1][0], std::to_string(a));
    EXPECT_EQ(rows[a + 1][1], std::to_string(a));
  }
}

TEST(ReturnsFile, ClosingBeforeEveryAgentCameIsAnError) {
  const fs::path file = test::temp_dir("returns_short") / "returns.csv";
  ReturnsWriter w(file, ReturnsFormat::csv, 2, 1);
  const double r[] = {1};
  w.add(1, r);
  EXPECT_THROW(w.close(), std::logic_error);
  const double wrong_size[] = {1, 2};
  EXPECT_THROW(w.add(0, wrong_size), std::logic_error);
}

TEST(ReturnsFile, DamagedCsvIsRefusedWithTheLine) {
  const fs::path dir = test::temp_dir("returns_bad_csv");
  const fs::path file = dir / "returns.csv";
  test::write_file(file, "agent,1,2\n0,1,2\n1,1,abc\n");
  EXPECT_NE(error_of(file, 2, 1).find("returns.csv:3: 'abc' is not a finite number"),
            std::string::npos);
  test::write_file(file, "agent,1,2\n0,1,2\n1,1\n");
  EXPECT_NE(error_of(file, 2, 1).find("returns.csv:3: 2 fields, the header has 3"),
            std::string::npos);
  test::write_file(file, "agent,1,2\n0,1,2\n5,1,2\n");
  EXPECT_NE(error_of(file, 2, 1).find("returns.csv:3: the row of agent 1 holds agent '5'"),
            std::string::npos);
  test::write_file(file, "agent,1,2\n0,inf,2\n");
  EXPECT_NE(error_of(file, 2, 1).find("returns.csv:2: 'inf' is not a finite number"),
            std::string::npos);
  test::write_file(file, "agent,1,2\n");
  EXPECT_NE(error_of(file, 2, 1).find("no agents"), std::string::npos);
  test::write_file(file, "agent,1,2,3\n0,1,2,3\n");
  EXPECT_NE(error_of(file, 2, 1).find("returns.csv:1: expected the header agent,1,...,2"),
            std::string::npos);
  EXPECT_NE(error_of(dir / "none.csv", 2, 1).find("none.csv: missing"), std::string::npos);
}

TEST(ReturnsFile, DamagedNpyIsRefusedWithWhatIsWrong) {
  const fs::path dir = test::temp_dir("returns_bad_npy");
  const fs::path file = dir / "returns.npy";
  {
    ReturnsWriter w(file, ReturnsFormat::npy, 2, 2);
    const double r[] = {1, 2};
    w.add(0, r);
    w.add(1, r);
    w.close();
  }
  const std::string good = test::read_file(file);
  EXPECT_EQ(error_of(file, 2, 2), "");
  EXPECT_NE(error_of(file, 3, 2).find("2 episodes, curve.csv has 3"), std::string::npos);
  test::write_file(file, good.substr(0, good.size() - 1));
  EXPECT_NE(error_of(file, 2, 2).find("bytes, a (2, 2) float32 matrix takes"), std::string::npos);
  test::write_file(file, good.substr(0, 20));
  EXPECT_NE(error_of(file, 2, 2).find("header is cut short"), std::string::npos);
  std::string f8 = good;
  f8.replace(f8.find("<f4"), 3, "<f8");
  test::write_file(file, f8);
  EXPECT_NE(error_of(file, 2, 2).find("expected little-endian float32"), std::string::npos);
  std::string nan = good;
  const auto bits = std::bit_cast<std::uint32_t>(std::numeric_limits<float>::quiet_NaN());
  std::memcpy(nan.data() + nan.size() - 4, &bits, 4);
  test::write_file(file, nan);
  EXPECT_NE(error_of(file, 2, 2).find("agent 1, episode 2: not a finite number"),
            std::string::npos);
  test::write_file(file, "PK\x03\x04 not numpy");
  EXPECT_NE(error_of(file, 2, 2).find("not a NumPy 1.0 file"), std::string::npos);
}

TEST(ReturnsFile, FormatsByName) {
  EXPECT_EQ(returns_format("csv"), ReturnsFormat::csv);
  EXPECT_EQ(returns_format("npy"), ReturnsFormat::npy);
  EXPECT_THROW(returns_format("parquet"), std::invalid_argument);
  EXPECT_STREQ(returns_file_name(ReturnsFormat::npy), "returns.npy");
  const fs::path dir = test::temp_dir("returns_find");
  EXPECT_TRUE(find_returns_file(dir).empty());
  test::write_file(dir / "returns.npy", "");
  EXPECT_EQ(find_returns_file(dir), dir / "returns.npy");
}

}  // namespace
}  // namespace irl
