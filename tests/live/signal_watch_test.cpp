// irl live's stop on SIGINT or SIGTERM: the watch calls back once, also for a signal
// that came before it or that the kernel gave to a thread which does not block it (a
// driver's thread with a mask of its own), and no signal ends the process. Each test
// runs in a process of its own (gtest_discover_tests), so the handler it installs
// touches no other test.
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "live/signal_watch.h"

namespace irl::live {
namespace {

using namespace std::chrono_literals;

/// A thread with SIGTERM and SIGINT unblocked, as a library may start one; it waits
/// until released.
class UnblockedThread {
 public:
  UnblockedThread() {
    std::promise<void> ready;
    auto started = ready.get_future();
    thread_ = std::thread([this, &ready] {
      sigset_t set;
      sigemptyset(&set);
      sigaddset(&set, SIGTERM);
      sigaddset(&set, SIGINT);
      pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
      ready.set_value();
      while (!release_) std::this_thread::sleep_for(1ms);
    });
    started.wait();
  }
  ~UnblockedThread() {
    release_ = true;
    thread_.join();
  }
  pthread_t handle() { return thread_.native_handle(); }

 private:
  std::atomic<bool> release_{false};
  std::thread thread_;
};

TEST(SignalWatch, ASignalToAThreadThatDoesNotBlockItStopsCleanlyOnce) {
  SignalWatch::block();
  std::atomic<int> calls{0};
  std::promise<void> called;
  {
    SignalWatch watch([&] {
      if (++calls == 1) called.set_value();
    });
    UnblockedThread driver;
    // Without the handler, SIGTERM's default action here would end the test's process.
    ASSERT_EQ(pthread_kill(driver.handle(), SIGTERM), 0);
    ASSERT_EQ(called.get_future().wait_for(10s), std::future_status::ready);
    ASSERT_EQ(pthread_kill(driver.handle(), SIGINT), 0);
    ASSERT_EQ(kill(getpid(), SIGTERM), 0);
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_EQ(calls, 1);
  // After the watch: still no signal ends the process.
  UnblockedThread driver;
  ASSERT_EQ(pthread_kill(driver.handle(), SIGTERM), 0);
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(calls, 1);
}

TEST(SignalWatch, ASignalBeforeTheWatchIsTakenByIt) {
  SignalWatch::block();
  ASSERT_EQ(kill(getpid(), SIGINT), 0);  // pending: blocked in the only thread
  std::promise<void> called;
  SignalWatch watch([&] { called.set_value(); });
  EXPECT_EQ(called.get_future().wait_for(10s), std::future_status::ready);
}

TEST(SignalWatch, AWatchWithoutASignalEndsWithoutCallingBack) {
  SignalWatch::block();
  bool called = false;
  {
    SignalWatch watch([&] { called = true; });
  }
  EXPECT_FALSE(called);
}

}  // namespace
}  // namespace irl::live
