#include "live/live_gestures.h"

#include <stdexcept>

#include <fmt/format.h>

namespace irl::live {

namespace {
// In an anonymous namespace, as live_delivery.cpp's: in a unity build the two meet, and
// an alias at namespace scope would shadow the other (clang 19's -Wshadow).
using Seconds = std::chrono::duration<double>;
}  // namespace

LiveGestures::LiveGestures(SessionBank& bank, Recognizer& recognizer, Hooks hooks,
                           double max_frames_per_second)
    : bank_(bank), recognizer_(&recognizer), hooks_(std::move(hooks)), stream_(recognizer.stream()),
      max_fps_(max_frames_per_second), tokens_(max_frames_per_second) {
  if (!stream_) throw std::invalid_argument("its recogniser takes no live input (no stream)");
  worker_ = std::thread([this] { recognise(); });
}

LiveGestures::~LiveGestures() {
  {
    std::lock_guard lock(queue_mutex_);
    stopping_ = true;
  }
  queue_ready_.notify_all();
  worker_.join();
}

bool LiveGestures::frame(const Chunk& chunk) {
  StreamEvent r;
  {
    std::lock_guard lock(frame_mutex_);
    // A token bucket: bursts of up to a second's frames, max_fps_ on average.
    const auto now = Clock::now();
    tokens_ = std::min(max_fps_, tokens_ + max_fps_ * Seconds(now - refilled_).count());
    refilled_ = now;
    if (tokens_ < 1) {
      ++dropped_;
      if (now - noticed_ < std::chrono::seconds(1)) return false;
      noticed_ = now;
      r.why = fmt::format("skeleton frames faster than {} per second: {} dropped so far",
                          max_fps_, dropped_);
    } else {
      tokens_ -= 1;
      r = stream_->feed(chunk);
    }
  }
  const bool present = r.present;
  handle(std::move(r));
  return present;
}

void LiveGestures::hold(bool down) {
  StreamEvent r;
  {
    std::lock_guard lock(frame_mutex_);
    r = stream_->hold(down);
  }
  handle(std::move(r));
}

void LiveGestures::handle(StreamEvent r) {
  switch (r.kind) {
    case StreamEvent::Kind::began:
      if (hooks_.began) hooks_.began();
      break;
    case StreamEvent::Kind::abandoned:
      if (hooks_.abandoned) hooks_.abandoned();
      break;
    case StreamEvent::Kind::ended:
      deliver(r);
      break;
    case StreamEvent::Kind::none:
      break;
  }
  if (!r.why.empty() && hooks_.notice) hooks_.notice(r.why);
}

void LiveGestures::deliver(const StreamEvent& ended) {
  std::filesystem::path file;
  int id = 0;
  try {
    if (!ended.save) throw std::logic_error("the stream ended a recording without saving it");
    id = bank_.add_file(ended.save, file);
  } catch (const std::exception& e) {
    if (hooks_.abandoned) hooks_.abandoned();
    if (hooks_.notice) hooks_.notice(fmt::format("gesture not saved: {}", e.what()));
    return;
  }
  {
    std::lock_guard lock(queue_mutex_);
    queue_.push_back({id, file, {}});
  }
  queue_ready_.notify_one();
}

void LiveGestures::run_on_worker(std::function<void()> job) {
  {
    std::lock_guard lock(queue_mutex_);
    queue_.push_back({0, {}, std::move(job)});
  }
  queue_ready_.notify_one();
}

void LiveGestures::use(Recognizer& recognizer) {
  auto stream = recognizer.stream();
  if (!stream) throw std::invalid_argument("its recogniser takes no live input (no stream)");
  std::lock_guard lock(frame_mutex_);
  recognizer_ = &recognizer;
  stream_ = std::move(stream);
}

void LiveGestures::play(const std::vector<Chunk>& chunks, const std::atomic<bool>& stop) {
  const auto start = Clock::now();
  for (const Chunk& c : chunks) {
    if (stop.load()) return;
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<Clock::duration>(Seconds(c.t - chunks.front().t)));
    frame(c);
  }
}

bool LiveGestures::busy() const {
  std::lock_guard lock(queue_mutex_);
  return recognising_ || !queue_.empty();
}

void LiveGestures::recognise() {
  for (;;) {
    Item g;
    {
      std::unique_lock lock(queue_mutex_);
      recognising_ = false;
      queue_ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      g = queue_.front();
      queue_.pop_front();
      recognising_ = true;
    }
    if (g.job) {
      g.job();
      continue;
    }
    try {
      const auto t0 = Clock::now();
      const Recognition r = recognizer_->recognize(g.file);
      const double seconds = Seconds(Clock::now() - t0).count();
      Prediction p = r.prediction;
      if (p.label < 0 || !(p.confidence > 0)) p = {kNoLabel, 0.0};
      bank_.recognized(g.id, p);
      if (hooks_.recognised) hooks_.recognised(g.id, {p, g.id, r.detail}, seconds);
    } catch (const std::exception& e) {
      if (hooks_.abandoned) hooks_.abandoned();
      if (hooks_.notice)
        hooks_.notice(fmt::format("gesture {} not recognised: {}", g.id, e.what()));
    }
  }
}

}  // namespace irl::live
