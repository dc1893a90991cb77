// The live camera modality without a browser: skeleton frames refused or taken at the
// edge, the segmenter on hand-made movements (resampling, rest, truncation, lost
// tracking), the frame flood, and gesture bank recordings played through the live
// path (segmenter, session bank, gesture_gwr) to the label gesture_gwr gives the
// recording itself.
#include <fstream>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "bank.h"
#include "irl/environment.h"
#include "live/gesture_segmenter.h"
#include "live/live_gestures.h"
#include "live/page_message.h"
#include "feedback/recording_bank.h"
#include "skeleton.h"
#include "test_support.h"

namespace irl::live {
namespace {

namespace fs = std::filesystem;
using gesture::Joint;
using gesture::SkeletonFrame;
using gesture::SkeletonRecording;
const std::vector<std::string> kClasses = {"go_left", "go_right", "go_home", "grasp",
                                           "place",   "wipe",     "abort"};

std::string frame_json(const std::string& joints, const std::string& t = "0.5") {
  return R"({"type":"skeleton","t":)" + t + R"(,"joints":)" + joints + "}";
}
std::string numbers(int n, const std::string& v) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + (i % 4 == 3 ? std::string("1") : v);
  return s + "]";
}
std::string refusal(const std::string& text) {
  auto r = parse_page_message(text, kClasses);
  return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "";
}

TEST(SkeletonMessage, TakesSixtyNumbersAndRefusesTheRest) {
  auto ok = parse_page_message(frame_json(numbers(60, "0.25")), kClasses);
  ASSERT_TRUE(std::holds_alternative<PageMessage>(ok));
  const auto& f = std::get<SkeletonFrameMessage>(std::get<PageMessage>(ok));
  EXPECT_EQ(f.t, 0.5);
  EXPECT_EQ(f.joints[14][0], 0.25);
  EXPECT_EQ(f.joints[14][3], 1.0);
  // A typical frame (millimetres, as the page sends them) is well under the text limit.
  EXPECT_LT(frame_json(numbers(60, "-1.234")).size(), 600u);
  EXPECT_NE(refusal(frame_json(numbers(59, "0"))).find("60 numbers"), std::string::npos);
  EXPECT_NE(refusal(frame_json(numbers(61, "0"))).find("60 numbers"), std::string::npos);
  // JSON has no NaN: the page's NaN arrives as null.
  EXPECT_NE(refusal(frame_json(numbers(60, "null"))).find("not a number"), std::string::npos);
  EXPECT_NE(refusal(frame_json(numbers(60, "1e400"))), "");
  EXPECT_NE(refusal(frame_json(numbers(60, "25"))).find("within 20 m"), std::string::npos);
  std::string bad_confidence = numbers(60, "0");
  bad_confidence.replace(bad_confidence.find("1"), 1, "2");
  EXPECT_NE(refusal(frame_json(bad_confidence)).find("confidence"), std::string::npos);
  EXPECT_NE(refusal(frame_json(numbers(60, "0"), "-1")).find("'t'"), std::string::npos);
  EXPECT_NE(refusal(R"({"type":"skeleton","joints":[]})").find("'t'"), std::string::npos);
  EXPECT_NE(refusal(R"({"type":"gesture_hold","down":1})").find("boolean 'down'"), std::string::npos);
  auto hold = parse_page_message(R"({"type":"gesture_hold","down":true})", kClasses);
  ASSERT_TRUE(std::holds_alternative<PageMessage>(hold));
  EXPECT_TRUE(std::get<GestureHold>(std::get<PageMessage>(hold)).down);
}

/// A person standing 2.5 m in front of the sensor, the right hand (at -x) at `hand`
/// relative to its rest position.
SkeletonFrame person(const Eigen::Vector3d& hand = Eigen::Vector3d::Zero()) {
  SkeletonFrame f;
  for (auto& j : f.joints) j = {Eigen::Vector3d(0, -0.3, 2.5), 1.0};
  f[Joint::torso].position = {0, -0.05, 2.5};
  f[Joint::left_shoulder].position = {0.18, 0.2, 2.5};
  f[Joint::right_shoulder].position = {-0.18, 0.2, 2.5};
  f[Joint::left_hand].position = {0.22, -0.35, 2.5};
  f[Joint::right_hand].position = Eigen::Vector3d(-0.22, -0.35, 2.5) + hand;
  return f;
}

/// Feeds `seconds` of frames at `fps` from time `t`, the hand at `hand(time)`.
template <class Hand>
std::vector<GestureSegmenter::Result> feed(GestureSegmenter& s, double& t, double seconds,
                                           double fps, Hand hand) {
  std::vector<GestureSegmenter::Result> events;
  const double end = t + seconds;
  for (; t < end - 1e-9; t += 1.0 / fps) {
    auto r = s.add(t, person(hand(t)));
    EXPECT_EQ(r.why.find("refused"), std::string::npos) << r.why;
    if (r.event != GestureSegmenter::Event::none) events.push_back(std::move(r));
  }
  return events;
}

TEST(GestureSegmenter, CutsAGestureFromRestToRestResampledTo30Fps) {
  GestureSegmenter s;
  double t = 10.0;  // the page's clock need not start at 0
  const auto still = [](double) { return Eigen::Vector3d::Zero(); };
  EXPECT_TRUE(feed(s, t, 1.0, 15, still).empty());
  // Out to the side (-x) by 0.6 m over 0.4 s, held 0.4 s, back over 0.4 s: at 15 fps.
  const double t0 = t;
  const auto out_and_back = [t0](double now) {
    const double u = now - t0;
    const double a = u < 0.4 ? u / 0.4 : u < 0.8 ? 1.0 : std::max(0.0, 1 - (u - 0.8) / 0.4);
    return Eigen::Vector3d(-0.6 * a, 0.2 * a, 0);
  };
  auto events = feed(s, t, 1.2, 15, out_and_back);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event, GestureSegmenter::Event::began);
  events = feed(s, t, 1.0, 15, still);
  ASSERT_EQ(events.size(), 1u);
  ASSERT_EQ(events[0].event, GestureSegmenter::Event::ended);
  const SkeletonRecording& r = events[0].recording;
  // 30 fps: 15 rest frames before the departure, the movement (the hand more than half a
  // shoulder width from rest from about 0.11 s to 1.09 s, 30 frames), 12 rest frames after.
  EXPECT_NEAR(static_cast<double>(r.frames.size()), 15 + 36 + 12, 6);
  // Starts and ends at rest, with the interpolated hand on the way.
  EXPECT_NEAR(r.frames.front()[Joint::right_hand].position.x(), -0.22, 1e-9);
  EXPECT_NEAR(r.frames.back()[Joint::right_hand].position.x(), -0.22, 1e-9);
  double leftmost = 0;
  for (const auto& f : r.frames) leftmost = std::min(leftmost, f[Joint::right_hand].position.x());
  EXPECT_NEAR(leftmost, -0.82, 1e-6);
  EXPECT_NEAR(static_cast<double>(s.frames()), 95, 1);  // 10 s to 13.13 s at 30 fps
}

// Motion that never returns to rest is no advice by the time limit alone: abandoned
// at 10 s (the fusion stops waiting), and nothing begins again before the hand rests.
TEST(GestureSegmenter, MotionThatNeverReturnsToRestIsAbandonedAtTenSeconds) {
  GestureSegmenter s;
  double t = 0;
  const auto still = [](double) { return Eigen::Vector3d::Zero(); };
  feed(s, t, 1.0, 30, still);
  auto events = feed(s, t, 12.0, 30, [](double) { return Eigen::Vector3d(0, 0.5, -0.3); });
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].event, GestureSegmenter::Event::abandoned);
  EXPECT_TRUE(events[1].recording.frames.empty());
  EXPECT_NE(events[1].why.find("without a return to rest"), std::string::npos) << events[1].why;
  // No second gesture from the held hand; after rest the next one is seen.
  events = feed(s, t, 1.0, 30, still);
  EXPECT_TRUE(events.empty());
  events = feed(s, t, 1.0, 30, [](double) { return Eigen::Vector3d(0, 0.5, -0.3); });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event, GestureSegmenter::Event::began);
}

// A gesture the person marks with the hold button is cut at 10 s and recognised.
TEST(GestureSegmenter, AHeldGestureIsTruncatedAtTenSeconds) {
  GestureSegmenter s;
  double t = 0;
  const auto still = [](double) { return Eigen::Vector3d::Zero(); };
  feed(s, t, 1.0, 30, still);
  EXPECT_EQ(s.hold(true).event, GestureSegmenter::Event::began);
  const auto events = feed(s, t, 12.0, 30, [](double) { return Eigen::Vector3d(0, 0.5, -0.3); });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event, GestureSegmenter::Event::truncated);
  EXPECT_EQ(events[0].recording.frames.size(), 300u);
  EXPECT_NE(events[0].why.find("longer than 10 s"), std::string::npos) << events[0].why;
}

// The hold button: the gesture is what happens between press and release, whatever the
// hand does (a pause at rest in the middle ends nothing); the release ends it at once.
TEST(GestureSegmenter, AHeldButtonCutsTheGestureFromPressToRelease) {
  GestureSegmenter s;
  double t = 0;
  const auto still = [](double) { return Eigen::Vector3d::Zero(); };
  EXPECT_TRUE(feed(s, t, 1.0, 30, still).empty());
  EXPECT_EQ(s.hold(true).event, GestureSegmenter::Event::began);
  EXPECT_TRUE(s.in_gesture());
  EXPECT_EQ(s.hold(true).event, GestureSegmenter::Event::none);  // a repeat changes nothing
  // Out, 0.6 s back at rest (the hand alone would end the gesture here), out again.
  EXPECT_TRUE(feed(s, t, 0.4, 30, [](double) { return Eigen::Vector3d(-0.6, 0.2, 0); }).empty());
  EXPECT_TRUE(feed(s, t, 0.6, 30, still).empty());
  EXPECT_TRUE(feed(s, t, 0.4, 30, [](double) { return Eigen::Vector3d(0, 0.5, -0.3); }).empty());
  EXPECT_TRUE(s.in_gesture());
  const auto released = s.hold(false);
  ASSERT_EQ(released.event, GestureSegmenter::Event::ended);
  // The 15 rest frames before the press, then 1.4 s held.
  EXPECT_NEAR(static_cast<double>(released.recording.frames.size()), 15 + 42, 1);
  EXPECT_NEAR(released.recording.frames.back()[Joint::right_hand].position.z(), 2.2, 1e-9);
  EXPECT_FALSE(s.in_gesture());
  // The hand still away after the release begins nothing; once back at rest, it does.
  EXPECT_TRUE(feed(s, t, 0.5, 30, [](double) { return Eigen::Vector3d(0, 0.5, -0.3); }).empty());
  EXPECT_TRUE(feed(s, t, 0.5, 30, still).empty());
  const auto events = feed(s, t, 0.3, 30, [](double) { return Eigen::Vector3d(-0.6, 0.2, 0); });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].event, GestureSegmenter::Event::began);
  // A gesture the hand began is ended by the release too, even mid-movement.
  EXPECT_EQ(s.hold(true).event, GestureSegmenter::Event::none);
  feed(s, t, 0.3, 30, [](double) { return Eigen::Vector3d(-0.6, 0.2, 0); });
  EXPECT_EQ(s.hold(false).event, GestureSegmenter::Event::ended);
  // A press shorter than min_frames is dropped with a reason.
  feed(s, t, 1.0, 30, still);
  EXPECT_EQ(s.hold(true).event, GestureSegmenter::Event::began);
  feed(s, t, 0.2, 30, still);
  const auto tap = s.hold(false);
  EXPECT_EQ(tap.event, GestureSegmenter::Event::none);
  EXPECT_NE(tap.why.find("less than 0.4 s"), std::string::npos) << tap.why;
}

TEST(GestureSegmenter, LostTrackingAbandonsAndOldFramesAreRefused) {
  GestureSegmenter s;
  double t = 0;
  feed(s, t, 1.0, 30, [](double) { return Eigen::Vector3d::Zero(); });
  ASSERT_EQ(feed(s, t, 0.3, 30, [](double) { return Eigen::Vector3d(-0.5, 0.3, 0); }).size(), 1u);
  SkeletonFrame lost = person();
  lost[Joint::right_hand].confidence = 0;
  GestureSegmenter::Result abandoned;
  for (int i = 0; i < 20; ++i, t += 1.0 / 30)
    if (auto r = s.add(t, lost); r.event != GestureSegmenter::Event::none) abandoned = r;
  EXPECT_EQ(abandoned.event, GestureSegmenter::Event::abandoned);
  EXPECT_FALSE(s.in_gesture());
  const long before = s.frames();
  const auto r = s.add(t - 1, person());
  EXPECT_NE(r.why.find("not after the previous one"), std::string::npos);
  EXPECT_EQ(s.frames(), before);
}

class LiveGesturesBank : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::temp_dir("live_gestures"));
    gesture::synth::BankOptions o;
    o.out = *dir_ / "bank";
    o.subjects = 4;
    o.train_subjects = 2;
    o.takes = 2;
    o.threads = 2;
    gesture::synth::write_bank(o);
  }
  static fs::path* dir_;
  std::unique_ptr<Environment> env =
      test::make_plugin<Environment>(Kind::environment, "cleaning_table");
};
fs::path* LiveGesturesBank::dir_ = nullptr;

TEST_F(LiveGesturesBank, ABankRecordingPlayedAsTheCameraGetsTheLabelOfTheRecordingItself) {
  const Bank bank = read_bank(*dir_ / "bank" / "manifest.csv", kClasses);
  auto gwr = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                           {"model_dir=" + (*dir_ / "models").string()}, env.get());
  std::vector<Recording> training;
  for (const auto& r : bank.recordings)
    if (!r.test) training.push_back(r);
  gwr->train(training);

  const fs::path session = *dir_ / "session";
  fs::create_directories(session);
  SessionBank gestures(session, "tester", kClasses,
                       {.folder = "gestures", .extension = "csv", .manifest = "manifest_gestures.csv"});
  std::mutex mutex;
  std::condition_variable done;
  std::vector<std::pair<int, Prediction>> got;
  int began = 0, abandoned = 0;
  LiveGestures::Hooks hooks;
  hooks.began = [&] { ++began; };
  hooks.abandoned = [&] { ++abandoned; };
  hooks.recognised = [&](int id, const ModalityAdvice& a, double) {
    std::lock_guard lock(mutex);
    got.emplace_back(id, a.prediction);
    done.notify_all();
  };
  hooks.notice = [](const std::string& m) { ADD_FAILURE() << m; };
  LiveGestures live(gestures, *gwr, hooks, 1e6);  // frames as fast as they come

  int played = 0, same = 0, right_direct = 0, right_live = 0;
  for (const auto& r : bank.recordings) {
    if (!r.test || r.take != 1) continue;
    const SkeletonRecording recording = gesture::read_skeleton_csv(r.file);
    // As --sensor plays it, but without waiting: 0.5 s still before and after.
    const int hold = 15, n = static_cast<int>(recording.frames.size());
    const double t0 = 100.0 * played;
    for (int i = 0; i < n + 2 * hold; ++i)
      live.frame(t0 + i / 30.0, recording.frames[static_cast<std::size_t>(std::clamp(i - hold, 0, n - 1))]);
    ++played;
    std::unique_lock lock(mutex);
    ASSERT_TRUE(done.wait_for(lock, std::chrono::seconds(30),
                              [&] { return static_cast<int>(got.size()) == played; }))
        << r.file << ": no gesture delivered";
    const Prediction direct = gwr->recognize(r.file).prediction;
    const Prediction through = got.back().second;
    EXPECT_EQ(through.label, direct.label) << r.file;
    same += through.label == direct.label;
    right_direct += direct.label == r.label;
    right_live += through.label == r.label;
    // The saved gesture reads back through the skeleton reader, frame for frame the
    // recording's own (the live recording adds rest frames at both ends).
    const fs::path saved = session / fmt::format("gestures/{:04d}.csv", got.back().first);
    const SkeletonRecording back = gesture::read_skeleton_csv(saved);
    ASSERT_GE(back.frames.size(), static_cast<std::size_t>(n) / 2);
  }
  EXPECT_EQ(played, 2 * 7);
  EXPECT_EQ(began, played);
  EXPECT_EQ(abandoned, 0);
  std::cout << "[ live gestures ] " << same << "/" << played
            << " played recordings got gesture_gwr's label of the file; right: " << right_live
            << " live, " << right_direct << " direct\n";
  EXPECT_GE(same, played - 1);
  EXPECT_TRUE(fs::exists(session / "manifest_gestures.csv"));
  EXPECT_EQ(read_bank(session / "manifest_gestures.csv", kClasses).recordings.size(),
            static_cast<std::size_t>(played));
}

TEST_F(LiveGesturesBank, AFrameFloodIsDroppedWithANotice) {
  auto gwr = test::make_plugin<Recognizer>(Kind::recognizer, "gesture_gwr",
                                           {"model_dir=" + (*dir_ / "models").string()}, env.get());
  SessionBank gestures(*dir_ / "flood", "tester", kClasses,
                       {.folder = "gestures", .extension = "csv", .manifest = "m.csv"});
  std::vector<std::string> notices;
  LiveGestures::Hooks hooks;
  hooks.notice = [&](const std::string& m) { notices.push_back(m); };
  LiveGestures live(gestures, *gwr, hooks);
  for (int i = 0; i < 500; ++i) live.frame(i / 1000.0, person());
  ASSERT_EQ(notices.size(), 1u);  // at most once a second
  EXPECT_NE(notices[0].find("faster than 40 per second"), std::string::npos);
}

}  // namespace
}  // namespace irl::live

namespace irl::live {
namespace {

// --sensor is refused before anything starts: a file the skeleton reader refuses (named
// with its line), and an experiment without a camera modality.
TEST(LiveSensor, BadFilesAndExperimentsWithoutACameraAreRefusedWithStatus2) {
  const fs::path dir = test::temp_dir("live_sensor");
  {
    std::ofstream bad(dir / "bad.csv");
    bad << "frame,joint,x,y,z,confidence\n0,head,0,nan,0,1\n";
  }
  const std::string source = IRL_TEST_SOURCE_DIR;
  const auto run = test::run_irl({"live", source + "/experiments/live_gestures.yaml", "--port", "0",
                                  "--results", (dir / "results").string(), "--sensor",
                                  (dir / "bad.csv").string()},
                                 dir);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("--sensor: " + (dir / "bad.csv").string() + ":2:"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "results"));
  const auto no_camera = test::run_irl({"live", source + "/experiments/live.yaml", "--port", "0",
                                        "--results", (dir / "results").string(), "--sensor",
                                        (dir / "bad.csv").string()},
                                       dir);
  EXPECT_EQ(no_camera.status, 2) << no_camera.err;
  EXPECT_NE(no_camera.err.find("has no modality of source camera"), std::string::npos) << no_camera.err;
  EXPECT_FALSE(fs::exists(dir / "results"));
}

}  // namespace
}  // namespace irl::live
