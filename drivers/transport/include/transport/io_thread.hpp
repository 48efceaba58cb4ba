// IoThread: a driver's own I/O thread — started by activate(), stopped and joined by
// deactivate() — and PublishedCounters, counters the I/O thread owns and the supervisor reads
// (relaxed atomics: each count exact, the set not a snapshot of one instant).
#pragma once

#include <pthread.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

namespace graspd::transport {

class IoThread {
 public:
  IoThread() = default;
  IoThread(const IoThread&) = delete;
  IoThread& operator=(const IoThread&) = delete;
  ~IoThread() { stop(); }

  // body(running) runs until running reads false; it must check it at least every ~50 ms.
  void start(const std::string& name, std::function<void(const std::atomic<bool>&)> body) {
    stop();
    running_.store(true);
    thread_ = std::thread([this, name, body = std::move(body)] {
      pthread_setname_np(pthread_self(), name.substr(0, 15).c_str());
      body(running_);
    });
  }
  void stop() {
    running_.store(false);
    if (thread_.joinable()) thread_.join();
  }
  bool started() const { return thread_.joinable(); }

 private:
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
