// SupervisorWakeup: what the supervisor waits on between its 5 ms ticks, so that a worker's
// answer (forces, a plan), a goal's intake answer or a command is acted on when it comes rather
// than at the next tick (issue 23: contact → forces in a millisecond). The tick stays: the loop's
// snapshots, time-outs and the watchdog are still looked at every 5 ms.
//
// Who may notify: any non-real-time thread (the worker, the goal intake, command()'s caller; a
// stop request is seen at the next tick). The control loop never does: its side stays
// wait-free, and the supervisor reads its snapshots each tick. A notification that comes while
// the supervisor is busy is kept for its next wait, so none is lost; several coalesce into one
// wake-up.
// waitFromSupervisor: the ONE supervisor thread. Both calls take a mutex for a few instructions.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace graspd::service {

class SupervisorWakeup {
 public:
  void notifyFromNonRt() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = true;
    }
    ready_.notify_one();
  }
  // Until notified or timeout_ns (≥ 0) passed. True when notified (the notification is taken).
  bool waitFromSupervisor(std::int64_t timeout_ns) {
    std::unique_lock<std::mutex> lock(mutex_);
    const bool notified = ready_.wait_for(lock, std::chrono::nanoseconds(timeout_ns), [this] { return pending_; });
    pending_ = false;
    return notified;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  bool pending_ = false;
};

}  // namespace graspd::service
