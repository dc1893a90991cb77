// The depth camera as the live camera (docs/gestures.md, "Depth camera"): depth
// recordings of a bank turned into skeletons by the streaming depth tracker and played
// through the live path (segmenter, session bank, gesture_gwr trained on the skeleton
// bank); OpenNI2's Dummy device opened and streamed (it shows no person); a device that
// is not there and bad depth input refused.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "bank.h"
#include "depth.h"
#include "depth_skeleton.h"
#include "irl/environment.h"
#include "live/depth_camera.h"
#include "live/live_gestures.h"
#include "feedback/recording_bank.h"
#include "skeleton.h"
#include "test_support.h"

namespace irl::live {
namespace {

namespace fs = std::filesystem;
using gesture::Joint;
const std::vector<std::string> kClasses = {"go_left", "go_right", "go_home", "grasp",
                                           "place",   "wipe",     "abort"};

class LiveDepthBank : public ::testing::Test {
 protected:
  // IRL_LIVE_DEPTH_BANK=DIR measures on a bank made elsewhere (tools/make_gesture_bank
  // --depth; docs/gestures.md gives the figures on the default bank) instead of making one.
  static fs::path bank() {
    const char* other = std::getenv("IRL_LIVE_DEPTH_BANK");
    return other && *other ? fs::path(other) : *dir_ / "bank";
  }
  static bool own_bank() { return bank() == *dir_ / "bank"; }
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::temp_dir("live_depth"));
    if (!own_bank()) return;
    gesture::synth::write_bank({.out = *dir_ / "bank",
                                .subjects = 3,
                                .train_subjects = 2,
                                .takes = 2,
                                .depth = true,
                                .threads = 2});
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);  // 400 MB of depth frames
    delete dir_;
  }
  static fs::path* dir_;
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
};
fs::path* LiveDepthBank::dir_ = nullptr;

// One go_left of one subject (not the suite's bank: ctest runs each test in a process of
// its own, and the bank takes seconds, more under the sanitizers).
TEST(DepthSkeletonTracker, StreamedSkeletonsHaveTheTorsoShouldersAndBothHands) {
  const fs::path dir = test::temp_dir("depth_skeleton");
  gesture::synth::write_bank({.out = dir / "bank",
                              .subjects = 2,
                              .train_subjects = 1,
                              .takes = 1,
                              .classes = {gesture::synth::Gesture::go_left},
                              .depth = true});
  const Bank depth = read_bank(dir / "bank" / "manifest_depth.csv", kClasses);
  const fs::path folder = depth.recordings.front().file;
  const gesture::DepthRecording recording = gesture::read_depth_recording(folder);
  const gesture::SkeletonRecording s = gesture::track_skeleton(recording, folder);
  ASSERT_EQ(s.frames.size(), recording.frames.size());
  int hands_out = 0;
  for (const auto& f : s.frames) {
    ASSERT_TRUE(f[Joint::torso].tracked());
    EXPECT_EQ(f[Joint::torso].confidence, 1);
    // The model's shoulders: the person's right at -x, 0.9 trunk widths apart, level.
    EXPECT_LT(f[Joint::right_shoulder].position.x(), f[Joint::left_shoulder].position.x());
    EXPECT_NEAR(f[Joint::right_shoulder].position.y(), f[Joint::left_shoulder].position.y(), 1e-9);
    EXPECT_GT(f[Joint::neck].position.y(), f[Joint::torso].position.y());
    EXPECT_FALSE(f[Joint::left_elbow].tracked());
    hands_out += f[Joint::left_hand].confidence == 1 || f[Joint::right_hand].confidence == 1;
  }
  EXPECT_GT(hands_out, 0) << folder << ": no frame with a hand out of the trunk";
  // The stored skeleton reads back through the skeleton reader unchanged (to the format's
  // precision).
  const fs::path csv = dir / "tracked.csv";
  gesture::write_skeleton_csv(csv, s);
  const gesture::SkeletonRecording back = gesture::read_skeleton_csv(csv);
  ASSERT_EQ(back.frames.size(), s.frames.size());
  EXPECT_NEAR(back.frames[10][Joint::torso].position.z(), s.frames[10][Joint::torso].position.z(),
              5e-4);
}

TEST_F(LiveDepthBank, ADepthRecordingPlayedAsTheCameraReachesTheRecogniser) {
  const Bank skeletons = read_bank(bank() / "manifest.csv", kClasses);
  const Bank depth = read_bank(bank() / "manifest_depth.csv", kClasses);
  auto gwr = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                           {"model_dir=" + (*dir_ / "models").string()}, env.get());
  std::vector<Recording> training;
  for (const auto& r : skeletons.recordings)
    if (!r.test) training.push_back(r);
  gwr->train(training);

  SessionBank gestures(
      *dir_ / "session", "tester", kClasses,
      {.folder = "gestures", .extension = "csv", .manifest = "manifest_gestures.csv"});
  std::mutex mutex;
  std::condition_variable done;
  std::vector<Prediction> got;
  int began = 0, abandoned = 0;
  LiveGestures::Hooks hooks;
  hooks.began = [&] { ++began; };
  hooks.abandoned = [&] { ++abandoned; };
  hooks.recognised = [&](int, const ModalityAdvice& a, double) {
    std::lock_guard lock(mutex);
    got.push_back(a.prediction);
    done.notify_all();
  };
  int notices = 0;
  hooks.notice = [&](const std::string& m) {
    ++notices;
    std::cout << "notice: " << m << std::endl;
  };
  int played = 0, missed = 0, split = 0, right_live = 0, right_skeleton = 0, same = 0;
  for (std::size_t i = 0; i < depth.recordings.size(); ++i) {
    const auto& r = depth.recordings[i];
    if (!r.test) continue;
    // As a depth camera gives it, but without waiting: depth images (chunk_kind::depth),
    // 0.5 s standing still (the first and last image) before and after.
    const gesture::DepthRecording d = gesture::read_depth_recording(r.file);
    const CameraIntrinsics camera{d.intrinsics.fx, d.intrinsics.fy, d.intrinsics.cx, d.intrinsics.cy};
    const int n = static_cast<int>(d.frames.size());
    const double t0 = 100.0 * played;
    const std::size_t before = [&] {
      std::lock_guard lock(mutex);
      return got.size();
    }();
    // A stream of its own per recording, as a camera started for it (the tracker's
    // medians start afresh).
    LiveGestures live(gestures, *gwr, hooks, 1e6);
    Chunk chunk;
    for (int f = 0; f < n + 30; ++f) {
      depth_chunk(t0 + f / 30.0, camera, d.frames[static_cast<std::size_t>(std::clamp(f - 15, 0, n - 1))], chunk);
      live.frame(chunk);
    }
    ++played;
    // Whatever the recording made is recognised once nothing waits for recognition (the
    // recording ends standing still, so a gesture has ended by then, or never will).
    for (int k = 0; k < 3000 && live.busy(); ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::unique_lock lock(mutex);
    if (got.size() == before) {
      ++missed;
      std::cout << r.file << ": no gesture delivered" << std::endl;
      continue;
    }
    if (got.size() > before + 1) ++split;
    // The same take's skeleton (the bank's rows are in the same order).
    ASSERT_EQ(skeletons.recordings[i].file.stem(), r.file.filename()) << "rows out of step";
    const Prediction direct = gwr->recognize(skeletons.recordings[i].file).prediction;
    right_live += got.back().label == r.label;
    right_skeleton += direct.label == r.label;
    same += got.back().label == direct.label;
  }
  std::cout << "[ live depth ] " << played
            << " depth recordings played as the camera: " << right_live
            << " right (the same takes' skeletons: " << right_skeleton << "), " << same
            << " with the skeleton's label, " << missed << " not delivered, " << split
            << " cut in two or more (the last part counted); " << began << " gestures began, "
            << abandoned << " abandoned\n";
  if (own_bank()) {
    EXPECT_EQ(played, 14);
    EXPECT_EQ(missed, 0);
    EXPECT_EQ(split, 0);
    EXPECT_EQ(began, played);
    EXPECT_EQ(abandoned, 0);
    EXPECT_EQ(notices, 0);
  }
  // Better than chance (2 of 14) by far, although the recogniser learnt from skeletons.
  EXPECT_GE(right_live, played / 2);
}

// irl live refuses a depth source before anything starts: a folder that is no depth
// recording, a device that is not there, two cameras at once; status 2, no session.
TEST(LiveDepthCamera, IrlLiveRefusesBadDepthSourcesWithStatus2) {
  const fs::path dir = test::temp_dir("live_depth_cli");
  fs::create_directories(dir / "empty");
  const std::string experiment =
      std::string(IRL_TEST_SOURCE_DIR) + "/experiments/live_gestures.yaml";
  auto live = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"live", experiment,  "--port",
                                     "0",    "--results", (dir / "results").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_irl(args, dir);
  };
  const auto folder = live({"--sensor", (dir / "empty").string()});
  EXPECT_EQ(folder.status, 2) << folder.err;
  EXPECT_NE(folder.err.find("--sensor: " + (dir / "empty").string()), std::string::npos)
      << folder.err;
  const auto device = live({"--depth-camera", "no-such-device"});
  EXPECT_EQ(device.status, 2) << device.err;
  EXPECT_NE(device.err.find("--depth-camera: depth camera 'no-such-device'"), std::string::npos)
      << device.err;
  const auto both = live({"--depth-camera", "any", "--sensor", (dir / "empty").string()});
  EXPECT_EQ(both.status, 2) << both.err;
  EXPECT_NE(both.err.find("one camera at a time"), std::string::npos) << both.err;
  EXPECT_FALSE(fs::exists(dir / "results"));
}

TEST(LiveDepthCamera, ADeviceThatIsNotThereIsRefusedByName) {
  try {
    DepthCamera::open("no-such-device");
    FAIL() << "opened";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("depth camera 'no-such-device'"), std::string::npos) << what;
#ifdef IRL_HAVE_OPENNI2
    EXPECT_NE(what.find("no such device"), std::string::npos) << what;
#else
    EXPECT_NE(what.find("without OpenNI2"), std::string::npos) << what;
#endif
  }
}

#ifdef IRL_HAVE_OPENNI2
// OpenNI2's Dummy device (a driver Debian's libopenni2-0 ships): a real OpenNI2 stream,
// of 320x240 frames without a person, through the same streaming as a camera's. Opened,
// read and streamed for 1.5 s; what it saw goes to stderr, and the process ends with
// _Exit (the driver's threads outlive everything: openni_camera.cpp).
[[noreturn]] void stream_dummy_device() {
  auto camera = DepthCamera::open("Dummy");
  std::fprintf(stderr, "description: %s\nfx: %g\n", camera->description().c_str(),
               camera->intrinsics().fx);
  cv::Mat frame;
  const bool read = camera->read(frame, 2000);
  std::fprintf(stderr, "first frame: %d %dx%d type %d\n", read, frame.cols, frame.rows,
               frame.type());
  auto env = test::make_plugin<Environment>(Kind::environment, "cleaning_table");
  auto gwr = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr", {}, env.get());
  // Removed by hand: _Exit below runs no test's end.
  const fs::path dir = test::temp_dir("live_dummy");
  SessionBank gestures(dir, "tester", kClasses,
                       {.folder = "gestures", .extension = "csv", .manifest = "m.csv"});
  std::atomic<int> began{0};
  LiveGestures::Hooks hooks;
  hooks.began = [&] { ++began; };
  {
    LiveGestures live(gestures, *gwr, hooks);
    std::atomic<bool> stop{false};
    std::thread stopper([&] {
      // Long enough for the first report on a loaded machine (it comes after the
      // first second of frames), short of the second one (10 s later).
      std::this_thread::sleep_for(std::chrono::milliseconds(2500));
      stop = true;
    });
    stream_depth_camera(*camera, live, stop, stderr, 10);
    stopper.join();
  }
  std::fprintf(stderr, "gestures begun: %d\n", began.load());
  std::fflush(stderr);
  std::error_code ec;
  fs::remove_all(dir, ec);
  std::_Exit(0);
}

TEST(LiveDepthCamera, OpenNiDummyDeviceStreamsFramesWithoutAPerson) {
  // After its first second the stream reports frames (not 0), none with a person (the
  // seconds rounded: 2 where the report's frame came late).
  EXPECT_EXIT(stream_dummy_device(), ::testing::ExitedWithCode(0),
              "320x240 at 30 fps.*fx: [1-9].*first frame: 1 320x240 type 2\n.*: [1-9][0-9]* "
              "frames in [12] s, a person in 0\n.*gestures begun: 0\n");
}
#endif

}  // namespace
}  // namespace irl::live
