// WakeupSignal: what one non-real-time thread sleeps on until a deadline, so that the work
// another thread hands it is taken when it comes rather than at its next look (issue 23: wake
// on what it waits for). graspd's supervisor sleeps on one between its 5 ms ticks (woken by a
// worker's or the goal intake's answer, or a command); the worker sleeps on one between its
// looks at the loop's snapshots (woken by a job from the supervisor).
//
// The deadline is absolute on CLOCK_MONOTONIC (rt::monotonicNowNs, the clock of the loop's
// snapshots; libstdc++'s steady_clock is that clock), so a waiter's phase-locked looks keep their
// timing. A notification that comes while the owner is busy is kept for its next wait, so none
// is lost; several coalesce into one wake-up.
// notifyFromNonRt: any non-real-time thread. waitUntilFromOwner: the ONE thread that sleeps on
// it. Both take a mutex for a few instructions: the control loop never touches one (its side
// stays wait-free; others read its snapshots).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace graspd::rt {

class WakeupSignal {
 public:
  void notifyFromNonRt() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = true;
    }
    ready_.notify_one();
  }
  // Until notified or CLOCK_MONOTONIC reaches deadline_ns. True when notified (then taken).
  bool waitUntilFromOwner(std::int64_t deadline_ns) {
    const std::chrono::steady_clock::time_point deadline{std::chrono::nanoseconds(deadline_ns)};
    std::unique_lock<std::mutex> lock(mutex_);
    const bool notified = ready_.wait_until(lock, deadline, [this] { return pending_; });
    pending_ = false;
    return notified;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  bool pending_ = false;
};

}  // namespace graspd::rt
