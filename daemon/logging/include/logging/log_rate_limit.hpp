// LogRateLimit: at most `per_second` lines of one kind a second (graspd's refusals: a client
// sending 10 000 bad goals must not write 10 000 lines to the journal, each flushed), and how
// many were held back, handed out with the first line of a later second. Time is CLOCK_MONOTONIC ns, given by the
// caller. One thread; no allocation; never throws.
#pragma once

#include <cstdint>

namespace graspd::logging {

class LogRateLimit {
 public:
  explicit LogRateLimit(int per_second = 10) : per_second_(per_second) {}

  // True when a line may be written now. Starting a new second hands back, through
  // `held_back`, how many lines the last one held back (0: none), for one summary line.
  [[nodiscard]] bool allow(std::int64_t now_ns, std::uint64_t& held_back) noexcept {
    held_back = 0;
    if (now_ns - window_start_ns_ >= 1'000'000'000) {
      held_back = suppressed_;
      suppressed_ = 0;
      written_ = 0;
      window_start_ns_ = now_ns;
    }
    if (written_ < per_second_) {
      ++written_;
      return true;
    }
    ++suppressed_;
    return false;
  }

 private:
  int per_second_;
  int written_ = 0;
  std::uint64_t suppressed_ = 0;
  std::int64_t window_start_ns_ = 0;
};

}  // namespace graspd::logging
