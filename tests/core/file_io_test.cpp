// The shared file and text helpers: an atomic write leaves the old file or the new one
// and no temporary file, even when it fails; numbers parse strictly; splitting keeps
// empty fields.
#include "irl/file_io.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "test_support.h"

namespace irl {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FileIo, AtomicWriteCreatesTheFolderReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = test::temp_dir("file_io_write");
  const fs::path file = dir / "sub" / "a.txt";
  write_file_atomically(file, std::string("one\0two", 7));
  EXPECT_EQ(read_file(file), std::string("one\0two", 7));
  write_file_atomically(file, "second");
  EXPECT_EQ(read_file(file), "second");
  EXPECT_EQ(entries(dir / "sub"), std::vector<std::string>{"a.txt"});
}

TEST(FileIo, AFailedAtomicWriteNamesTheFileAndRemovesItsTemporary) {
  const fs::path dir = test::temp_dir("file_io_fail");
  // The target is a folder that is not empty: the rename fails after the write.
  test::write_file(dir / "target" / "inside.txt", "x");
  try {
    write_file_atomically(dir / "target", "bytes");
    ADD_FAILURE() << "a folder was replaced by a file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "target").string() + ": cannot write ("),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(entries(dir), std::vector<std::string>{"target"});
  EXPECT_EQ(read_file(dir / "target" / "inside.txt"), "x");
}

TEST(FileIo, ReadingAMissingFileNamesIt) {
  const fs::path missing = test::temp_dir("file_io_read") / "none.txt";
  try {
    read_file(missing);
    ADD_FAILURE() << "read a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string() + ": cannot read"), std::string::npos)
        << e.what();
  }
}

TEST(FileIo, NumbersParseStrictly) {
  EXPECT_EQ(parse_double("0.5"), 0.5);
  EXPECT_EQ(parse_double("-1e-3"), -1e-3);
  EXPECT_EQ(parse_double("42"), 42.0);
  for (const char* bad :
       {"", " 1", "1 ", "+1", "1,5", "inf", "-inf", "nan", "1e999", "0x10", "1e", "abc", "."})
    EXPECT_FALSE(parse_double(bad).has_value()) << "'" << bad << "'";
}

TEST(FileIo, SplittingKeepsEmptyFields) {
  using V = std::vector<std::string>;
  EXPECT_EQ(split("a,,b", ','), (V{"a", "", "b"}));
  EXPECT_EQ(split("", ','), (V{""}));
  EXPECT_EQ(split("abc", ','), (V{"abc"}));
  EXPECT_EQ(split("a,", ','), (V{"a", ""}));
  EXPECT_EQ(split("learner.alpha", '.'), (V{"learner", "alpha"}));
}

}  // namespace
}  // namespace irl
