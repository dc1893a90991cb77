#include "live/live_gestures.h"

#include <fmt/format.h>

namespace irl::live {

namespace {
// In an anonymous namespace, as live_delivery.cpp's: in a unity build the two meet, and
// an alias at namespace scope would shadow the other (clang 19's -Wshadow).
using Seconds = std::chrono::duration<double>;
}  // namespace

LiveGestures::LiveGestures(SessionBank& bank, Recognizer& recognizer, Hooks hooks,
                           double max_frames_per_second)
    : bank_(bank), recognizer_(recognizer), hooks_(std::move(hooks)),
      max_fps_(max_frames_per_second), tokens_(max_frames_per_second),
      worker_([this] { recognise(); }) {}

LiveGestures::~LiveGestures() {
  {
    std::lock_guard lock(queue_mutex_);
    stopping_ = true;
  }
  queue_ready_.notify_all();
  worker_.join();
}

void LiveGestures::frame(double t, const gesture::SkeletonFrame& frame) {
  GestureSegmenter::Result r;
  {
    std::lock_guard lock(frame_mutex_);
    // A token bucket: bursts of up to a second's frames, max_fps_ on average.
    const auto now = Clock::now();
    tokens_ = std::min(max_fps_, tokens_ + max_fps_ * Seconds(now - refilled_).count());
    refilled_ = now;
    if (tokens_ < 1) {
      ++dropped_;
      if (now - noticed_ < std::chrono::seconds(1)) return;
      noticed_ = now;
      r.why = fmt::format("skeleton frames faster than {} per second: {} dropped so far",
                          max_fps_, dropped_);
    } else {
      tokens_ -= 1;
      r = segmenter_.add(t, frame);
    }
  }
  handle(std::move(r));
}

void LiveGestures::hold(bool down) {
  GestureSegmenter::Result r;
  {
    std::lock_guard lock(frame_mutex_);
    r = segmenter_.hold(down);
  }
  handle(std::move(r));
}

void LiveGestures::handle(GestureSegmenter::Result r) {
  switch (r.event) {
    case GestureSegmenter::Event::began:
      if (hooks_.began) hooks_.began();
      break;
    case GestureSegmenter::Event::abandoned:
      if (hooks_.abandoned) hooks_.abandoned();
      break;
    case GestureSegmenter::Event::ended:
    case GestureSegmenter::Event::truncated:
      deliver(std::move(r.recording));
      break;
    case GestureSegmenter::Event::none:
      break;
  }
  if (!r.why.empty() && hooks_.notice) hooks_.notice(r.why);
}

void LiveGestures::deliver(gesture::SkeletonRecording recording) {
  std::filesystem::path file;
  int id = 0;
  try {
    id = bank_.add_file([&](const std::filesystem::path& tmp) { write_skeleton_csv(tmp, recording); },
                        file);
  } catch (const std::exception& e) {
    if (hooks_.abandoned) hooks_.abandoned();
    if (hooks_.notice) hooks_.notice(fmt::format("gesture not saved: {}", e.what()));
    return;
  }
  {
    std::lock_guard lock(queue_mutex_);
    queue_.emplace_back(id, file);
  }
  queue_ready_.notify_one();
}

void LiveGestures::play(const gesture::SkeletonRecording& recording, double still,
                        const std::atomic<bool>& stop) {
  if (recording.frames.empty()) return;
  const double dt = 1.0 / gesture::kFramesPerSecond;
  const int hold = static_cast<int>(std::lround(still * gesture::kFramesPerSecond));
  const int total = static_cast<int>(recording.frames.size()) + 2 * hold;
  const auto start = Clock::now();
  for (int i = 0; i < total && !stop.load(); ++i) {
    const int k = std::clamp(i - hold, 0, static_cast<int>(recording.frames.size()) - 1);
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(Seconds(i * dt)));
    frame(i * dt, recording.frames[static_cast<std::size_t>(k)]);
  }
}

bool LiveGestures::busy() const {
  std::lock_guard lock(queue_mutex_);
  return recognising_ || !queue_.empty();
}

void LiveGestures::recognise() {
  for (;;) {
    std::pair<int, std::filesystem::path> g;
    {
      std::unique_lock lock(queue_mutex_);
      recognising_ = false;
      queue_ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      g = queue_.front();
      queue_.pop_front();
      recognising_ = true;
    }
    try {
      const auto t0 = Clock::now();
      const Recognition r = recognizer_.recognize(g.second);
      const double seconds = Seconds(Clock::now() - t0).count();
      Prediction p = r.prediction;
      if (p.label < 0 || !(p.confidence > 0)) p = {kNoLabel, 0.0};
      bank_.recognized(g.first, p);
      if (hooks_.recognised) hooks_.recognised(g.first, {p, g.first, r.detail}, seconds);
    } catch (const std::exception& e) {
      if (hooks_.abandoned) hooks_.abandoned();
      if (hooks_.notice)
        hooks_.notice(fmt::format("gesture {} not recognised: {}", g.first, e.what()));
    }
  }
}

}  // namespace irl::live
