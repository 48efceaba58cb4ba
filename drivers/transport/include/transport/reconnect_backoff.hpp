// ReconnectBackoff: how long a driver I/O thread waits before its next connection attempt —
// initial_ms after the first failure, doubling up to max_ms; reset() after a good connection.
#pragma once

#include <algorithm>

namespace graspd::transport {

class ReconnectBackoff {
 public:
  ReconnectBackoff(int initial_ms, int max_ms) noexcept : initial_ms_(initial_ms), max_ms_(max_ms), next_ms_(initial_ms) {}
  // The wait before the next attempt, and doubles the one after.
  int nextDelayMs() noexcept {
    const int delay = next_ms_;
    next_ms_ = std::min(max_ms_, next_ms_ * 2);
    return delay;
  }
  void reset() noexcept { next_ms_ = initial_ms_; }

 private:
  int initial_ms_;
  int max_ms_;
  int next_ms_;
};

}  // namespace graspd::transport
