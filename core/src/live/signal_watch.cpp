#include "live/signal_watch.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace irl::live {
namespace {

// The pipe lives to the end of the process: a handler running in another thread may
// write to it at any time, so it is never closed (nor its numbers reused).
int pipe_fds[2] = {-1, -1};
constexpr char kSignal = 's';
constexpr char kQuit = 'q';

void on_signal(int) {
  const int saved = errno;
  const ssize_t written = write(pipe_fds[1], &kSignal, 1);  // full pipe: one is enough
  (void)written;
  errno = saved;
}

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

void SignalWatch::block() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    if (pipe2(pipe_fds, O_CLOEXEC) != 0 || fcntl(pipe_fds[1], F_SETFL, O_NONBLOCK) != 0)
      throw std::runtime_error("signal watch: no pipe: " + std::string(std::strerror(errno)));
    struct sigaction action {};
    action.sa_handler = on_signal;
    action.sa_flags = SA_RESTART;
    sigfillset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
  });
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

SignalWatch::SignalWatch(std::function<void()> on_signal) : on_signal_(std::move(on_signal)) {
  thread_ = std::thread([this] {
    // The one thread of ours that takes the signals; the handler wakes the read below.
    const sigset_t set = stop_signals();
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    bool called = false;
    for (;;) {
      char byte = 0;
      const ssize_t n = read(pipe_fds[0], &byte, 1);
      if (n < 0 && errno == EINTR) continue;
      if (n != 1 || byte == kQuit) break;
      if (!called) {
        called = true;
        on_signal_();
      }
    }
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
  });
}

SignalWatch::~SignalWatch() {
  // The write end does not block (for the handler): a pipe full of signals is read by
  // the watch's thread, which is running, until the quit fits.
  while (write(pipe_fds[1], &kQuit, 1) != 1 && (errno == EAGAIN || errno == EINTR))
    std::this_thread::yield();
  thread_.join();
}

}  // namespace irl::live
