// SignalWatcher: SIGTERM, SIGINT and SIGHUP as readable events (signalfd) instead of handlers,
// so the supervisor handles them in its own loop: no async-signal-safety traps, and the control
// loop never sees a signal. Construct it in main() before any thread starts: the signals are
// blocked in the calling thread, and every thread started later inherits the mask.
#pragma once

namespace graspd::service {

enum class SignalEvent { None, Terminate, Interrupt, Hangup };

class SignalWatcher {
 public:
  SignalWatcher();  // throws std::system_error
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;
  // Non-blocking: the next pending signal, or None.
  SignalEvent poll();

 private:
  int fd_ = -1;
};

}  // namespace graspd::service
