// JobWakeup: what the worker sleeps on between its looks, so that a job (a plan to make, a force
// task) is taken when the supervisor queues it rather than at the worker's next look (issue 23:
// wake on what it waits for; the poll period was 0.5 ms of each goal's way to its plan).
//
// The deadline is absolute on CLOCK_MONOTONIC (rt::monotonicNowNs, the clock of the loop's
// snapshots; libstdc++'s steady_clock is that clock), so the worker's phase-locked looks keep
// their timing. A notification that comes while the worker is busy is kept for its next wait,
// so none is lost; several coalesce into one wake-up.
// notifyFromSupervisor: the supervisor thread (and stop()); waitUntilFromWorker: the ONE worker
// thread. Both take a mutex for a few instructions; the control loop never touches this.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace graspd::worker {

class JobWakeup {
 public:
  void notifyFromSupervisor() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = true;
    }
    ready_.notify_one();
  }
  // Until notified or CLOCK_MONOTONIC reaches deadline_ns. True when notified (then taken).
  bool waitUntilFromWorker(std::int64_t deadline_ns) {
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

}  // namespace graspd::worker
