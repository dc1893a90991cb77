#include "live/live_delivery.h"

#include <algorithm>
#include <cmath>

namespace irl::live {

namespace {

using Seconds = std::chrono::duration<double>;

/// A modality that said it began and then never delivered (a page closed mid-word)
/// stops being waited for after the longest utterance and some margin.
constexpr Seconds kInProgressLimit{35.0};

LiveDelivery::Clock::duration to_duration(double seconds) {
  return std::chrono::duration_cast<LiveDelivery::Clock::duration>(Seconds(seconds));
}

}  // namespace

LiveDelivery::LiveDelivery(std::vector<std::string> modalities,
                           std::unique_ptr<Integration> integration, double theta_min,
                           LiveTiming timing, Listener listener)
    : names_(std::move(modalities)),
      integration_(std::move(integration)),
      theta_min_(theta_min),
      timing_(timing),
      listener_(std::move(listener)),
      slots_(names_.size()),
      scratch_(names_.size()) {}

bool LiveDelivery::any_pending() const {
  return std::any_of(slots_.begin(), slots_.end(), [](const Slot& s) { return s.pending; });
}

bool LiveDelivery::any_in_progress() const {
  const auto now = Clock::now();
  return std::any_of(slots_.begin(), slots_.end(), [&](const Slot& s) {
    return s.in_progress && now - s.delivered < kInProgressLimit;
  });
}

bool LiveDelivery::wait_ready(std::unique_lock<std::mutex>& lock,
                              Clock::time_point deadline) const {
  for (;;) {
    if (!waiting_) return any_pending();
    if (released_) {
      released_ = false;
      return any_pending();
    }
    const auto now = Clock::now();
    if (any_pending()) {
      if (!any_in_progress()) return true;
      Clock::time_point first = Clock::time_point::max();
      for (const auto& s : slots_)
        if (s.pending) first = std::min(first, s.delivered);
      const auto limit = first + to_duration(timing_.fusion_window);
      if (now >= limit) return true;
      changed_.wait_until(lock, limit);
      continue;
    }
    if (paused_ && asking_) {  // time stands still while paused
      changed_.wait(lock);
      deadline += Clock::now() - now;
      continue;
    }
    if (now >= deadline) return false;
    changed_.wait_until(lock, deadline);
  }
}

Prediction LiveDelivery::fuse(bool asked, Clock::time_point started) const {
  const auto now = Clock::now();
  Clock::time_point latest = started;
  AdviceRecord record;
  record.asked = asked;
  record.modalities.resize(slots_.size());
  for (std::size_t m = 0; m < slots_.size(); ++m) {
    Slot& s = slots_[m];
    if (s.pending) {
      record.modalities[m] = std::move(s.advice);
      latest = std::max(latest, s.delivered);
    }
    scratch_[m] = record.modalities[m].prediction;
    s.pending = false;
    s.advice = {};
  }
  record.fused = integration_->integrate(scratch_);
  record.accepted = record.fused.confidence > theta_min_;
  record.waited = Seconds(now - started).count();
  record.latency = Seconds(now - latest).count();
  last_ = record;
  return record.fused;
}

Prediction LiveDelivery::deliver(int, Rng&) const {
  const auto started = Clock::now();
  std::unique_lock lock(mutex_);
  const double window = window_locked();
  if (waiting_ && listener_.asking) listener_.asking(window);
  auto deadline = started + to_duration(window);
  asking_ = true;
  released_ = false;
  bool ready = wait_ready(lock, deadline);
  // A modality still in progress when the window closes is waited for a little longer.
  if (!ready && waiting_ && any_in_progress())
    ready = wait_ready(lock, Clock::now() + to_duration(timing_.fusion_window));
  asking_ = false;
  if (!ready) {
    ++unanswered_;
    last_ = AdviceRecord{};
    last_.asked = true;
    last_.modalities.resize(slots_.size());
    last_.waited = Seconds(Clock::now() - started).count();
    return {};
  }
  unanswered_ = 0;
  const Prediction p = fuse(true, started);
  const AdviceRecord record = last_;
  lock.unlock();
  if (listener_.fused) listener_.fused(record);
  return p;
}

bool LiveDelivery::volunteered(Prediction& advice) const {
  const auto started = Clock::now();
  std::unique_lock lock(mutex_);
  if (!any_pending() || !wait_ready(lock, started)) return false;
  unanswered_ = 0;
  advice = fuse(false, started);
  const AdviceRecord record = last_;
  lock.unlock();
  if (listener_.fused) listener_.fused(record);
  return true;
}

void LiveDelivery::begin(std::size_t m) {
  std::lock_guard lock(mutex_);
  if (m >= slots_.size()) return;
  slots_[m].in_progress = true;
  if (!slots_[m].pending) slots_[m].delivered = Clock::now();
  changed_.notify_all();
}

void LiveDelivery::cancel(std::size_t m) {
  std::lock_guard lock(mutex_);
  if (m >= slots_.size()) return;
  slots_[m].in_progress = false;
  changed_.notify_all();
}

void LiveDelivery::deliver_modality(std::size_t m, ModalityAdvice advice) {
  std::lock_guard lock(mutex_);
  if (m >= slots_.size()) return;
  Slot& s = slots_[m];
  s.pending = true;
  s.in_progress = false;
  s.advice = std::move(advice);
  s.delivered = Clock::now();
  changed_.notify_all();
}

void LiveDelivery::set_waiting(bool wait) {
  std::lock_guard lock(mutex_);
  waiting_ = wait;
  changed_.notify_all();
}

void LiveDelivery::set_paused(bool paused) {
  std::lock_guard lock(mutex_);
  paused_ = paused;
  changed_.notify_all();
}

void LiveDelivery::set_full_pace(bool full) {
  std::lock_guard lock(mutex_);
  full_pace_ = full;
  if (!full) unanswered_ = 0;
}

double LiveDelivery::window() const {
  std::lock_guard lock(mutex_);
  return window_locked();
}

double LiveDelivery::window_locked() const {
  const double full = timing_.advice_window;
  if (!full_pace_ || unanswered_ < kFullWindows) return full;
  return std::max(std::min(full, kShortestWindow),
                  full * std::pow(0.5, unanswered_ - kFullWindows + 1));
}

void LiveDelivery::release() {
  std::lock_guard lock(mutex_);
  if (asking_) released_ = true;
  changed_.notify_all();
}

AdviceRecord LiveDelivery::last() const {
  std::lock_guard lock(mutex_);
  return last_;
}

}  // namespace irl::live
