// SIGINT and SIGTERM turned into a clean stop of irl live (docs/live.md): a handler
// that only writes a byte to a pipe, and a thread of its own that reads the pipe and
// calls back. The handler runs in whichever thread the kernel picks, so a thread that
// does not block the signals (OpenBLAS starts its workers when it loads, before irl
// blocks anything; a driver may set its own mask) cannot take one with the default
// action, which would end the process (docs/gestures.md, "Depth camera").
#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace irl::live {

class SignalWatch final {
 public:
  /// Installs the handler and blocks SIGINT and SIGTERM in the calling thread and in the
  /// threads it creates later: from here on neither signal ends the process; each waits
  /// for a watch. Called before any thread starts; idempotent.
  static void block();

  /// Calls on_signal, on the watch's thread, for the first SIGINT or SIGTERM that no
  /// earlier watch took (also one that came after block() but before this watch); later
  /// ones are ignored. block() must have been called; one watch at a time.
  explicit SignalWatch(std::function<void()> on_signal);
  ~SignalWatch();
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

 private:
  std::function<void()> on_signal_;
  std::thread thread_;
};

}  // namespace irl::live
