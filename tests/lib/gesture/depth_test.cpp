// Depth recordings: the folder reader and writer on good and bad input, the depth
// renderer against the pinhole model, and the hand tracker on rendered poses whose true
// hand position is known.
#include <cmath>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "depth.h"
#include "depth_renderer.h"
#include "hand_tracker.h"
#include "synthetic_trainer.h"
#include "test_support.h"

namespace irl::gesture {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using Vec = Eigen::Vector3d;

DepthRecording small_recording(int frames) {
  DepthRecording r;
  r.intrinsics = {28.123456789, 29.5, 16, 12};
  for (int i = 0; i < frames; ++i) {
    cv::Mat m(24, 32, CV_16UC1);
    for (int v = 0; v < m.rows; ++v)
      for (int u = 0; u < m.cols; ++u)
        m.at<std::uint16_t>(v, u) =
            static_cast<std::uint16_t>((u * 2053 + v * 97 + i * 7919) % 65536);
    m.at<std::uint16_t>(0, 0) = 0;
    m.at<std::uint16_t>(1, 1) = 65535;
    r.frames.push_back(m);
  }
  return r;
}

TEST(DepthRecording, ReadsWhatItWrites) {
  const auto dir = test::temp_dir("depth") / "take";
  const DepthRecording written = small_recording(3);
  write_depth_recording(dir, written);
  EXPECT_TRUE(fs::exists(dir / "frame_00002.png"));
  const DepthRecording back = read_depth_recording(dir);
  ASSERT_EQ(back.frames.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(back.frames[i].type(), CV_16UC1);
    EXPECT_EQ(cv::countNonZero(back.frames[i] != written.frames[i]), 0) << "frame " << i;
  }
  EXPECT_DOUBLE_EQ(back.intrinsics.fx, 28.123456789);
  EXPECT_DOUBLE_EQ(back.intrinsics.fy, 29.5);
  EXPECT_DOUBLE_EQ(back.intrinsics.cx, 16);
  EXPECT_DOUBLE_EQ(back.intrinsics.cy, 12);
  // A shorter recording written over it leaves none of the old frames behind.
  write_depth_recording(dir, small_recording(2));
  EXPECT_EQ(read_depth_recording(dir).frames.size(), 2u);
}

TEST(DepthRecording, WriterRefusesFramesThatAreNotDepth) {
  DepthRecording r = small_recording(2);
  r.frames[1] = cv::Mat(24, 32, CV_8UC1, cv::Scalar(3));
  try {
    write_depth_recording(test::temp_dir("depth") / "take", r);
    FAIL() << "an 8-bit frame was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("frame_00001.png (frame 1): not a CV_16UC1"));
  }
}

struct BadFolder {
  const char* name;
  std::function<void(const fs::path&)> spoil;
  std::vector<std::string> message;  // every part must appear
};

void write_yaml(const fs::path& dir, const std::string& text) {
  test::write_file(dir / "intrinsics.yaml", text);
}

void write_png(const fs::path& file, const cv::Mat& image) {
  ASSERT_TRUE(cv::imwrite(file.string(), image));
}

TEST(DepthRecording, RefusesBadFoldersNamingTheFileAndFrame) {
  const std::string k = "fx: 285\nfy: 285\ncx: 16\ncy: 12\n";
  const BadFolder cases[] = {
      {"missing folder",
       [](const fs::path& d) { fs::remove_all(d); },
       {"take: no such depth recording folder"}},
      {"a file",
       [](const fs::path& d) {
         fs::remove_all(d);
         test::write_file(d, "x");
       },
       {"take: not a folder"}},
      {"no intrinsics",
       [](const fs::path& d) { fs::remove(d / "intrinsics.yaml"); },
       {"intrinsics.yaml: missing"}},
      {"bad YAML",
       [](const fs::path& d) { write_yaml(d, "fx: [285, 1\nfy: 2\n"); },
       {"intrinsics.yaml:2:3: end of sequence flow not found"}},
      {"not a mapping",
       [](const fs::path& d) { write_yaml(d, "- 285\n- 285\n"); },
       {"intrinsics.yaml:1:1: expected a mapping"}},
      {"missing key",
       [](const fs::path& d) { write_yaml(d, "fx: 285\nfy: 285\ncx: 16\n"); },
       {"intrinsics.yaml: missing key 'cy'"}},
      {"unknown key",
       [&](const fs::path& d) { write_yaml(d, k + "fz: 1\n"); },
       {"intrinsics.yaml:5:1: unknown key 'fz'"}},
      {"repeated key",
       [&](const fs::path& d) { write_yaml(d, k + "fx: 3\n"); },
       {"intrinsics.yaml:5:1: key 'fx' given twice"}},
      {"not a number",
       [](const fs::path& d) { write_yaml(d, "fx: 285\nfy: abc\ncx: 16\ncy: 12\n"); },
       {"intrinsics.yaml:2:5: fy 'abc' is not a finite number"}},
      {"nan",
       [](const fs::path& d) { write_yaml(d, "fx: nan\nfy: 285\ncx: 16\ncy: 12\n"); },
       {"intrinsics.yaml:1:5: fx 'nan' is not a finite number"}},
      {"a list",
       [](const fs::path& d) { write_yaml(d, "fx: [1]\nfy: 285\ncx: 16\ncy: 12\n"); },
       {"fx '(not a scalar)'"}},
      {"zero focal length",
       [](const fs::path& d) { write_yaml(d, "fx: 0\nfy: 285\ncx: 16\ncy: 12\n"); },
       {"intrinsics.yaml:1:5: fx is 0; focal lengths are positive"}},
      {"negative focal length",
       [](const fs::path& d) { write_yaml(d, "fx: 285\nfy: -1\ncx: 16\ncy: 12\n"); },
       {"fy is -1"}},
      {"cx outside",
       [](const fs::path& d) { write_yaml(d, "fx: 285\nfy: 285\ncx: 40\ncy: 12\n"); },
       {"intrinsics.yaml: principal point (cx, cy) = (40, 12) lies outside the 32x24 image of "
        "frame_00000.png"}},
      {"cy negative",
       [](const fs::path& d) { write_yaml(d, "fx: 285\nfy: 285\ncx: 16\ncy: -1\n"); },
       {"(16, -1) lies outside"}},
      {"no frames",
       [](const fs::path& d) {
         for (int i = 0; i < 3; ++i) fs::remove(d / fmt::format("frame_{:05d}.png", i));
       },
       {"take: no frames (expected frame_00000.png"}},
      {"one frame",
       [](const fs::path& d) {
         fs::remove(d / "frame_00001.png");
         fs::remove(d / "frame_00002.png");
       },
       {"take: only one frame (frame_00000.png)"}},
      {"gap",
       [](const fs::path& d) { fs::remove(d / "frame_00001.png"); },
       {"frame_00001.png: missing; frames are numbered from 0 without gaps (frame_00000.png is "
        "followed by frame_00002.png)"}},
      {"no first frame",
       [](const fs::path& d) { fs::remove(d / "frame_00000.png"); },
       {"frame_00000.png: missing", "the first is frame_00001.png"}},
      {"bad frame name",
       [](const fs::path& d) { fs::copy_file(d / "frame_00000.png", d / "frame_3.png"); },
       {"frame_3.png: not a frame name"}},
      {"8-bit",
       [](const fs::path& d) {
         write_png(d / "frame_00002.png", cv::Mat(24, 32, CV_8UC1, cv::Scalar(9)));
       },
       {"frame_00002.png (frame 2): 8-bit image with 1 channel; depth frames are one-channel "
        "16-bit"}},
      {"3 channels",
       [](const fs::path& d) {
         write_png(d / "frame_00001.png", cv::Mat(24, 32, CV_16UC3, cv::Scalar(9, 9, 9)));
       },
       {"frame_00001.png (frame 1): 16-bit image with 3 channels"}},
      {"8-bit colour",
       [](const fs::path& d) {
         write_png(d / "frame_00001.png", cv::Mat(24, 32, CV_8UC3, cv::Scalar(9, 9, 9)));
       },
       {"frame_00001.png (frame 1): 8-bit image with 3 channels"}},
      {"wrong size",
       [](const fs::path& d) {
         write_png(d / "frame_00002.png", cv::Mat(12, 16, CV_16UC1, cv::Scalar(900)));
       },
       {"frame_00002.png (frame 2): 16x12 pixels, but frame_00000.png is 32x24"}},
      {"not a PNG",
       [](const fs::path& d) { test::write_file(d / "frame_00001.png", "not an image at all"); },
       {"frame_00001.png (frame 1): cannot read as a PNG image"}},
      {"truncated PNG",
       [](const fs::path& d) { fs::resize_file(d / "frame_00002.png", 60); },
       {"frame_00002.png (frame 2): cannot read"}},
  };
  for (const BadFolder& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir = test::temp_dir("depth-bad") / "take";
    write_depth_recording(dir, small_recording(3));
    c.spoil(dir);
    try {
      read_depth_recording(dir);
      ADD_FAILURE() << "read without complaint";
    } catch (const std::invalid_argument& e) {
      for (const std::string& part : c.message) EXPECT_THAT(e.what(), HasSubstr(part));
    }
  }
}

/// A standing adult of 1.75 m facing the sensor (mounted 1.2 m above the floor) at depth
/// z0, turned by yaw about the vertical; the gesturing arm's elbow and hand given in the
/// body frame with x towards the gesturing side, the other arm at rest.
struct ArmPose {
  const char* name;
  Vec elbow, hand;
};

SkeletonFrame standing(double z0, const ArmPose& arm, bool left_hand, double yaw = 0) {
  const double s = left_hand ? 1 : -1;  // a person's right side is at -x seen from the sensor
  std::array<Vec, kJoints> j;
  auto at = [&](Joint joint) -> Vec& { return j[static_cast<int>(joint)]; };
  auto mirror = [&](const Vec& p) { return Vec(s * p.x(), p.y(), p.z()); };
  at(Joint::head) = {0, 1.63, 0.01};
  at(Joint::neck) = {0, 1.46, 0.01};
  at(Joint::torso) = {0, 1.155, 0};
  at(left_hand ? Joint::left_shoulder : Joint::right_shoulder) = mirror({0.18, 1.43, 0});
  at(left_hand ? Joint::left_elbow : Joint::right_elbow) = mirror(arm.elbow);
  at(left_hand ? Joint::left_hand : Joint::right_hand) = mirror(arm.hand);
  at(left_hand ? Joint::right_shoulder : Joint::left_shoulder) = mirror({-0.18, 1.43, 0});
  at(left_hand ? Joint::right_elbow : Joint::left_elbow) = mirror({-0.21, 1.11, 0.02});
  at(left_hand ? Joint::right_hand : Joint::left_hand) = mirror({-0.22, 0.82, -0.04});
  for (double side : {-1.0, 1.0}) {
    at(side > 0 ? Joint::left_hip : Joint::right_hip) = {side * 0.09, 0.93, 0};
    at(side > 0 ? Joint::left_knee : Joint::right_knee) = {side * 0.09, 0.50, -0.01};
    at(side > 0 ? Joint::left_foot : Joint::right_foot) = {side * 0.11, 0.07, -0.03};
  }
  SkeletonFrame frame;
  const double c = std::cos(yaw), sn = std::sin(yaw);
  for (int i = 0; i < kJoints; ++i)
    frame.joints[i] = {
        Vec(c * j[i].x() + sn * j[i].z(), j[i].y() - 1.2, z0 - sn * j[i].x() + c * j[i].z()), 1.0};
  return frame;
}

const ArmPose kPoses[] = {
    {"hand to the side", {0.50, 1.43, 0}, {0.80, 1.43, 0}},
    {"raised above the head", {0.20, 1.76, 0}, {0.12, 2.05, -0.05}},
    {"reaching forward", {0.17, 1.38, -0.30}, {0.15, 1.35, -0.60}},
    {"down in front of the body", {0.22, 1.15, -0.05}, {0.05, 0.95, -0.25}},
    {"at table height", {0.25, 1.12, -0.10}, {0.20, 1.05, -0.40}},
};

synth::DepthRenderOptions exact() {
  synth::DepthRenderOptions o;
  o.noise.enabled = false;
  o.wall_m = 0;
  return o;
}

TEST(DepthRenderer, DrawsTheHandWhereTheIntrinsicsProjectIt) {
  const synth::DepthRenderOptions o = exact();
  const SkeletonFrame f = standing(2.3, kPoses[0], false);
  const cv::Mat depth = synth::render_depth(f, o);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(depth.size(), cv::Size(320, 240));
  const Intrinsics& k = o.camera.intrinsics;
  const Vec hand = f[Joint::right_hand].position;
  auto reading = [&](const Vec& p) {
    const Eigen::Vector2d uv = k.project(p);
    return depth.at<std::uint16_t>(static_cast<int>(std::lround(uv.y())),
                                   static_cast<int>(std::lround(uv.x())));
  };
  // The ray through the hand's centre enters the sphere |c| - r from the sensor.
  const double front = hand.z() - o.body.hand * hand.z() / hand.norm();
  EXPECT_NEAR(reading(hand), 1000 * front, 1.5);
  const Vec out(-1, 0, 0);  // the arm points to -x
  EXPECT_GT(reading(hand + (o.body.hand - 0.01) * out), 0);
  EXPECT_EQ(reading(hand + (o.body.hand + 0.015) * out), 0);
  EXPECT_EQ(reading(hand + Vec(0, o.body.hand + 0.015, 0)), 0);
  EXPECT_EQ(depth.at<std::uint16_t>(5, 5), 0);  // no wall: no reading
  // The head too, and a wall behind.
  synth::DepthRenderOptions walled = o;
  walled.wall_m = 4;
  const cv::Mat room = synth::render_depth(f, walled);
  EXPECT_EQ(room.at<std::uint16_t>(5, 5), 4000);
  const Vec head = f[Joint::head].position;
  EXPECT_NEAR(reading(head), 1000 * (head.z() - o.body.head * head.z() / head.norm()), 1.5);
}

TEST(DepthRenderer, NoiseIsTheSensorModelsAndDeterministic) {
  synth::DepthRenderOptions o;  // noise on, wall at 4 m
  const SkeletonFrame f = standing(2.3, kPoses[0], false);
  const cv::Mat a = synth::render_depth(f, o, 3), b = synth::render_depth(f, o, 3);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  EXPECT_GT(cv::countNonZero(a != synth::render_depth(f, o, 4)), 10000);
  o.seed = 2;
  EXPECT_GT(cv::countNonZero(a != synth::render_depth(f, o, 3)), 10000);
  // The wall's top rows: noise around 4 m with sigma = 1.2 + 1.9 (4 - 0.4)^2 mm.
  double sum = 0, square = 0;
  int n = 0, holes = 0;
  for (int v = 0; v < 20; ++v)
    for (int u = 0; u < a.cols; ++u) {
      const int d = a.at<std::uint16_t>(v, u);
      if (d == 0) {
        ++holes;
        continue;
      }
      sum += d - 4000, square += (d - 4000.0) * (d - 4000.0), ++n;
    }
  const double mean = sum / n, sigma = std::sqrt(square / n - mean * mean);
  EXPECT_NEAR(mean, 0, 1.0);
  EXPECT_NEAR(sigma, 1.2 + 1.9 * 3.6 * 3.6, 2.0);
  EXPECT_GT(holes, 0);
  EXPECT_LT(holes, 0.006 * 20 * a.cols);  // 0.2% dropouts
  // Holes along the person's outline: many more than the background's dropouts.
  const cv::Mat clean = synth::render_depth(f, exact());
  int edge = 0, edge_holes = 0;
  for (int v = 1; v + 1 < a.rows; ++v)
    for (int u = 1; u + 1 < a.cols; ++u) {
      const bool inside = clean.at<std::uint16_t>(v, u) > 0;
      if (inside &&
          (clean.at<std::uint16_t>(v, u - 1) == 0 || clean.at<std::uint16_t>(v, u + 1) == 0))
        ++edge, edge_holes += a.at<std::uint16_t>(v, u) == 0;
    }
  EXPECT_NEAR(static_cast<double>(edge_holes) / edge, o.noise.edge_holes, 0.1);
}

DepthRecording render_pose(double z0, const ArmPose& arm, bool left_hand, double yaw, double wall,
                           int frames, SkeletonRecording& truth) {
  truth.frames.assign(static_cast<std::size_t>(frames), standing(z0, arm, left_hand, yaw));
  synth::DepthRenderOptions o;
  o.wall_m = wall;
  return synth::render_depth_recording(truth, o);
}

// Tolerances: the hand within 5 cm in every frame, the hand relative to the torso within
// 7 cm (measured: at most 2 cm and 5 cm; the torso centre's height moves with the arms by
// a few centimetres).
constexpr double kHandTolerance = 0.05, kRelativeTolerance = 0.07;

TEST(HandTracker, RecoversARenderedHandInEveryPose) {
  struct Scene {
    double z, wall, yaw;
  };
  const Scene scenes[] = {{2.3, 4.0, 0}, {2.8, 0, 0.12}, {2.5, 3.5, -0.12}};
  for (const Scene& scene : scenes)
    for (const ArmPose& pose : kPoses)
      for (bool left : {false, true}) {
        SCOPED_TRACE(fmt::format("{}, {} hand, z {} m, wall {} m, yaw {}", pose.name,
                                 left ? "left" : "right", scene.z, scene.wall, scene.yaw));
        SkeletonRecording truth;
        const DepthRecording depth =
            render_pose(scene.z, pose, left, scene.yaw, scene.wall, 6, truth);
        const HandTrack track = track_hand(depth, "take");
        EXPECT_EQ(track.image_side, left ? 1 : -1);
        EXPECT_GT(track.body_scale, 0.35);
        EXPECT_LT(track.body_scale, 0.6);
        const Joint hand = left ? Joint::left_hand : Joint::right_hand;
        for (std::size_t i = 0; i < truth.frames.size(); ++i) {
          const HandFrame& f = track.frames[i];
          ASSERT_TRUE(f.person && f.found) << "frame " << i;
          const Vec h = truth.frames[i][hand].position,
                    torso = truth.frames[i][Joint::torso].position;
          EXPECT_LT((f.hand - h).norm(), kHandTolerance) << "frame " << i;
          EXPECT_LT((f.relative - (h - torso)).norm(), kRelativeTolerance) << "frame " << i;
          EXPECT_LT((f.hand - f.body_centre - f.relative).norm(), 1e-12);
        }
      }
}

TEST(HandTracker, FollowsTheHandThatMoves) {
  // Both arms out to the sides; only the right hand waves, up and down by 25 cm.
  SkeletonRecording truth;
  for (int i = 0; i < 30; ++i) {
    const double wave = 0.25 * std::sin(i * 0.4);
    SkeletonFrame f =
        standing(2.4, {"waving", {0.5, 1.43 + wave / 2, 0}, {0.78, 1.43 + wave, 0}}, false);
    const SkeletonFrame other = standing(2.4, kPoses[0], true);
    for (Joint j : {Joint::left_elbow, Joint::left_hand}) f[j] = other[j];
    truth.frames.push_back(f);
  }
  const DepthRecording depth = synth::render_depth_recording(truth, {});
  const HandTrack track = track_hand(depth, "take");
  EXPECT_EQ(track.image_side, -1);
  for (std::size_t i = 0; i < truth.frames.size(); ++i) {
    ASSERT_TRUE(track.frames[i].found) << "frame " << i;
    EXPECT_LT((track.frames[i].hand - truth.frames[i][Joint::right_hand].position).norm(),
              kHandTolerance)
        << "frame " << i;
  }
}

// The synthetic trainer's gestures, rendered as its bank does: the hand within 5 cm in
// at least 60% of each take's frames and 85% of all, and the gesturing hand's side found
// (measured on 84 takes, 12 subjects: 87% to 99% of the frames per gesture, 95% in all;
// the misses are hands folded back against the body in go_home and grasp, where the
// elbow is the arm's end).
TEST(HandTracker, TracksTheSyntheticTrainersGestures) {
  int within = 0, frames = 0;
  for (int g = 0; g < synth::kGestures; ++g) {
    const synth::Subject subject = synth::make_subject(7, g % 3);
    const synth::Take take = synth::synthesise_take(7, subject, synth::Gesture(g), 0);
    synth::DepthRenderOptions o;
    const double k = subject.height / 1.75;
    for (double* r : {&o.body.head, &o.body.neck, &o.body.trunk, &o.body.upper_arm, &o.body.forearm,
                      &o.body.hand, &o.body.thigh, &o.body.shin, &o.body.foot})
      *r *= k;
    o.seed = 11 + static_cast<std::uint64_t>(g);
    const HandTrack track = track_hand(synth::render_depth_recording(take.body, o), "take");
    SCOPED_TRACE(fmt::format("{} by {}", synth::kGestureNames[g], subject.id));
    EXPECT_EQ(track.image_side, take.hand == Joint::left_hand ? 1 : -1);
    int good = 0;
    for (std::size_t i = 0; i < take.body.frames.size(); ++i)
      good += track.frames[i].found &&
              (track.frames[i].hand - take.body.frames[i][take.hand].position).norm() < 0.05;
    EXPECT_GE(good, 0.6 * static_cast<double>(take.body.frames.size()));
    within += good, frames += static_cast<int>(take.body.frames.size());
  }
  EXPECT_GE(within, 0.85 * frames);
}

TEST(HandTracker, RefusesRecordingsWithoutAHand) {
  auto refused = [](const DepthRecording& r, const std::string& message) {
    try {
      track_hand(r, "bank/depth/take");
      ADD_FAILURE() << "tracked: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
    }
  };
  DepthRecording empty;
  empty.intrinsics = synth::DepthCamera{}.intrinsics;
  refused(empty, "bank/depth/take: no frames");
  DepthRecording nobody = empty;
  nobody.frames.assign(3, cv::Mat(240, 320, CV_16UC1, cv::Scalar(0)));
  refused(nobody, "bank/depth/take: no person found in any of the 3 frames");
  nobody.frames[1] = cv::Mat(240, 320, CV_16UC1, cv::Scalar(4000));  // a wall alone
  refused(nobody, "bank/depth/take: no person found in any of the 3 frames");
  DepthRecording tiny = empty;
  tiny.frames.assign(2, cv::Mat(2, 3, CV_16UC1, cv::Scalar(2000)));
  refused(tiny, "bank/depth/take: no person found in any of the 2 frames");
  nobody.frames[2] = cv::Mat(240, 320, CV_8UC1, cv::Scalar(0));
  refused(nobody, "bank/depth/take (frame 2): not a CV_16UC1 image");
}

}  // namespace
}  // namespace irl::gesture
