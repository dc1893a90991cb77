// The skeleton CSV reader on good and bad files.
#include <fstream>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "skeleton.h"
#include "test_support.h"

namespace irl::gesture {
namespace {

using ::testing::HasSubstr;

std::string rows_of_frame(int frame, double dx = 0) {
  std::string s;
  for (int j = 0; j < kJoints; ++j)
    s += std::to_string(frame) + "," + std::string(kJointNames[j]) + "," +
         std::to_string(0.1 * j + dx) + ",1.0,2.5,1\n";
  return s;
}

std::filesystem::path write(const std::filesystem::path& dir, const std::string& name,
                            const std::string& text) {
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file;
}

TEST(SkeletonCsv, ReadsWhatItWrites) {
  const auto dir = test::temp_dir("skeleton");
  SkeletonRecording r;
  r.frames.resize(3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < kJoints; ++j)
      r.frames[i].joints[j] = {Eigen::Vector3d(0.01 * i, 0.1 * j, 2.0),
                               j == 5 && i == 1 ? 0.0 : 0.9};
  write_skeleton_csv(dir / "r.csv", r);
  const SkeletonRecording back = read_skeleton_csv(dir / "r.csv");
  ASSERT_EQ(back.frames.size(), 3u);
  EXPECT_NEAR(back.frames[2][Joint::head].position.x(), 0.02, 1e-9);
  EXPECT_NEAR(back.frames[2][Joint::right_foot].position.y(), 1.4, 1e-9);
  EXPECT_FALSE(back.frames[1][Joint::left_hand].tracked());
  EXPECT_TRUE(back.frames[0][Joint::left_hand].tracked());
}

TEST(SkeletonCsv, AcceptsRowsOfAFrameInAnyJointOrder) {
  const auto dir = test::temp_dir("skeleton");
  std::string frame = rows_of_frame(0);
  // Move the head row to the end of the frame.
  const auto first_end = frame.find('\n') + 1;
  frame = frame.substr(first_end) + frame.substr(0, first_end);
  const auto r = read_skeleton_csv(write(dir, "r.csv", "frame,joint,x,y,z,confidence\n" + frame));
  EXPECT_NEAR(r.frames[0][Joint::head].position.x(), 0.0, 1e-12);
}

struct BadCsv {
  const char* name;
  std::string text;
  const char* message;
};

TEST(SkeletonCsv, RefusesBadFilesNamingTheLine) {
  const std::string h = "frame,joint,x,y,z,confidence\n";
  const std::string f0 = rows_of_frame(0);
  std::string nan_row = f0;
  nan_row.replace(nan_row.find(",1.0,"), 5, ",nan,");
  std::string word = f0;
  word.replace(word.find(",1.0,"), 5, ",up,");
  std::string unknown = f0;
  unknown.replace(unknown.find("neck"), 4, "nose");
  std::string missing = f0.substr(f0.find('\n') + 1);
  const BadCsv cases[] = {
      {"empty", "", "empty file"},
      {"header only", h, "no frames"},
      {"wrong header", "frame,joint,x,y,z\n" + f0, ":1: header is"},
      {"not a number", h + word, ":2: y 'up' is not a finite number"},
      {"nan", h + nan_row, ":2: y 'nan' is not a finite number"},
      {"unknown joint", h + unknown, ":3: unknown joint 'nose'"},
      {"out of order", h + f0 + rows_of_frame(2), ":17: frame 2 after frame 0"},
      {"backwards", h + f0 + rows_of_frame(1) + rows_of_frame(0), ":32: frame 0 after frame 1"},
      {"first not 0", h + rows_of_frame(1), ":2: frames are numbered from 0"},
      {"joint missing", h + missing + rows_of_frame(1), "frame 0 has no row for joint head"},
      {"joint twice", h + f0 + "0,torso,0,0,1,1\n", ":17: joint torso twice in frame 0"},
      {"confidence", h + f0.substr(0, f0.size() - 2) + "2\n", "confidence 2 outside [0, 1]"},
      {"fields", h + "0,head,1,2\n", ":2: 4 fields, expected 6"},
  };
  const auto dir = test::temp_dir("skeleton_bad");
  for (const auto& c : cases) {
    const auto file = write(dir, "bad.csv", c.text);
    try {
      read_skeleton_csv(file);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.message)) << c.name;
      EXPECT_THAT(e.what(), HasSubstr("bad.csv")) << c.name;
    }
  }
  EXPECT_THROW(read_skeleton_csv(dir / "missing.csv"), std::invalid_argument);
}

}  // namespace
}  // namespace irl::gesture
