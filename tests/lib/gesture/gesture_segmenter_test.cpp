// The gesture segmenter (gesture_segmenter.h) on synthetic skeletons, and the stream
// around it (gesture_stream.h) as a live session feeds it: chunks in, events out.
#include <gtest/gtest.h>

#include "gesture_segmenter.h"
#include "gesture_stream.h"
#include "lib/gesture/standing_person.h"
#include "skeleton.h"
#include "test_support.h"

namespace irl::gesture {
namespace {

using test::person;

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


/// A gesture out and back, as chunks at 30 fps from `t`: `still` s at rest, the hand out
/// 0.4 s, held 0.4 s, back 0.4 s, `still` s at rest.
std::vector<Chunk> gesture_chunks(double t, double still) {
  std::vector<Chunk> chunks;
  const double t0 = t + still;
  for (double now = t; now < t0 + 1.2 + still - 1e-9; now += 1.0 / 30) {
    const double u = now - t0;
    const double a = u < 0 ? 0 : u < 0.4 ? u / 0.4 : u < 0.8 ? 1.0 : std::max(0.0, 1 - (u - 0.8) / 0.4);
    chunks.push_back(skeleton_chunk(now, person(Eigen::Vector3d(-0.6 * a, 0.2 * a, 0))));
  }
  return chunks;
}

TEST(GestureStream, AChunkIsItsSkeletonFrameAndBack) {
  const SkeletonFrame f = person(Eigen::Vector3d(-0.3, 0.1, 0.05));
  const Chunk c = skeleton_chunk(1.5, f);
  EXPECT_EQ(c.kind, chunk_kind::skeleton);
  ASSERT_EQ(c.values.size(), 60u);
  const SkeletonFrame back = skeleton_of(c);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(back.joints[j].position, f.joints[j].position) << j;
    EXPECT_EQ(back.joints[j].confidence, f.joints[j].confidence) << j;
  }
  Chunk short_chunk = c;
  short_chunk.values.pop_back();
  EXPECT_THROW(skeleton_of(short_chunk), std::invalid_argument);
}

// The stream ends a gesture with a recording it saves as the skeleton format, refuses
// chunks it cannot take (naming why) without losing its place, and says whether a
// person is in view.
TEST(GestureStream, CutsAGestureAndSavesItAsASkeletonCsv) {
  GestureStream stream;
  std::vector<StreamEvent> events;
  bool always_present = true;
  for (const Chunk& c : gesture_chunks(0, 1.0)) {
    StreamEvent e = stream.feed(c);
    EXPECT_EQ(e.why, "");
    always_present = always_present && e.present;
    if (e.kind != StreamEvent::Kind::none) events.push_back(std::move(e));
  }
  EXPECT_TRUE(always_present);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, StreamEvent::Kind::began);
  ASSERT_EQ(events[1].kind, StreamEvent::Kind::ended);
  ASSERT_TRUE(events[1].save);
  const auto dir = irl::test::temp_dir("gesture_stream");
  events[1].save(dir / "g.csv");
  const SkeletonRecording saved = read_skeleton_csv(dir / "g.csv");
  EXPECT_NEAR(static_cast<double>(saved.frames.size()), 15 + 36 + 12, 6);

  const long frames = stream.frames();
  const StreamEvent audio = stream.feed(Chunk{10, "audio", std::vector<double>(160, 0.0)});
  EXPECT_NE(audio.why.find("not 'audio' chunks"), std::string::npos) << audio.why;
  const StreamEvent bad_depth = stream.feed(Chunk{10, chunk_kind::depth, {4, 4, 500, 500}});
  EXPECT_NE(bad_depth.why.find("width x height depths"), std::string::npos) << bad_depth.why;
  Chunk nan = skeleton_chunk(10, person());
  nan.values[5] = std::nan("");
  EXPECT_NE(stream.feed(nan).why.find("not finite"), std::string::npos);
  EXPECT_EQ(stream.frames(), frames);
  SkeletonFrame nobody;
  EXPECT_FALSE(stream.feed(skeleton_chunk(10, nobody)).present);
}

// A recording replayed as a camera gives it: the bank's frames at 30 fps with half a
// second standing still (its first and last frame) before and after.
TEST(GestureStream, AReplayedRecordingStandsStillHalfASecondAtBothEnds) {
  const auto dir = irl::test::temp_dir("gesture_replay");
  SkeletonRecording r;
  for (int i = 0; i < 20; ++i) r.frames.push_back(person(Eigen::Vector3d(-0.03 * i, 0, 0)));
  write_skeleton_csv(dir / "r.csv", r);
  const std::vector<Chunk> chunks = replay_recording(dir / "r.csv");
  ASSERT_EQ(chunks.size(), 20u + 2 * 15);
  EXPECT_DOUBLE_EQ(chunks[0].t, 0);
  EXPECT_NEAR(chunks.back().t, 49.0 / 30, 1e-12);
  const auto hand_x = [&](std::size_t i) {
    return skeleton_of(chunks[i])[Joint::right_hand].position.x();
  };
  EXPECT_NEAR(hand_x(0), hand_x(15), 1e-9);
  EXPECT_NEAR(hand_x(34), hand_x(49), 1e-9);
  EXPECT_NEAR(hand_x(34) - hand_x(15), -0.03 * 19, 2e-3);  // the CSV's millimetres
  EXPECT_THROW(replay_recording(dir / "missing.csv"), std::invalid_argument);
}

}  // namespace
}  // namespace irl::gesture
