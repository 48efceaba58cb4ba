// IoThread: a driver's own I/O thread — started by activate(), stopped and joined by
// deactivate() — and PublishedCounters, counters the I/O thread owns and the supervisor reads
// (relaxed atomics: each count exact, the set not a snapshot of one instant).
//
// The thread's scheduling comes from LinkSettings: SCHED_FIFO at io_priority (below the control
// loop's, so a busy machine delays nothing the loop depends on), set up by the thread itself
// before its body runs, with rt::setUpRealtimeThread's require-or-warn report; start() waits for
// that report and returns it in words for activate()'s message.
#pragma once

#include <pthread.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <future>
#include <string>
#include <thread>

#include "rt/thread_setup.hpp"
#include "transport/link_settings.hpp"

namespace graspd::transport {

class IoThread {
 public:
  IoThread() = default;
  IoThread(const IoThread&) = delete;
  IoThread& operator=(const IoThread&) = delete;
  ~IoThread() { stop(); }

  struct StartResult {
    bool ok = true;       // false: io_realtime "require" and the priority was not granted
    std::string report;   // "I/O thread dlr_hit2_io: SCHED_FIFO 70: yes" or what is missing
  };

  // body(running) runs until running reads false; it must check it at least every ~50 ms.
  StartResult start(const std::string& name, const LinkSettings& link, std::function<void(const std::atomic<bool>&)> body) {
    stop();
    running_.store(true);
    std::promise<StartResult> started;
    std::future<StartResult> result = started.get_future();
    thread_ = std::thread([this, name, link, body = std::move(body), started = std::move(started)]() mutable {
      StartResult r = setUp(name.substr(0, 15), link);
      const bool run = r.ok;
      started.set_value(std::move(r));
      if (run) body(running_);
    });
    StartResult r = result.get();
    if (!r.ok) stop();
    return r;
  }
  void stop() {
    running_.store(false);
    if (thread_.joinable()) thread_.join();
  }
  bool started() const { return thread_.joinable(); }

 private:
  static StartResult setUp(const std::string& name, const LinkSettings& link) {
    if (link.io_priority == 0) {
      pthread_setname_np(pthread_self(), name.c_str());
      return {true, "I/O thread " + name + ": ordinary (io_priority 0)"};
    }
    rt::RealtimeSettings s;
    s.policy = link.io_realtime_required ? rt::RealtimePolicy::Require : rt::RealtimePolicy::Warn;
    s.priority = link.io_priority;
    s.lock_memory = false;  // the process's mlockall (the loop's) covers the I/O threads too
    s.stack_prefault_bytes = 0;
    s.thread_name = name;
    const rt::RealtimeReport report = rt::setUpRealtimeThread(s);
    std::string text = "I/O thread " + name + ": " + report.summary();
    for (const std::string& w : report.warnings()) text += "; " + w;
    return {!report.refused, text};
  }

  std::atomic<bool> running_{false};
  std::thread thread_;
};

template <std::size_t N>
class PublishedCounters {
 public:
  void add(std::size_t index, std::uint64_t n = 1) noexcept { counts_[index].fetch_add(n, std::memory_order_relaxed); }
  void set(std::size_t index, std::uint64_t value) noexcept { counts_[index].store(value, std::memory_order_relaxed); }
  std::uint64_t get(std::size_t index) const noexcept { return counts_[index].load(std::memory_order_relaxed); }

 private:
  std::array<std::atomic<std::uint64_t>, N> counts_{};
};

}  // namespace graspd::transport
