// RtLogDrain: the normal-thread side of rt::RtLogQueue — moves the control loop's records into
// an spdlog logger (journald-friendly stdout under systemd), with the record's level, and says
// once per drain how many records the queue had to drop since the previous one.
// Not real-time: call from the supervisor (or a logging thread), e.g. every 10–100 ms.
#pragma once

#include <cstdint>
#include <memory>

#include <spdlog/logger.h>

#include "rt/rt_log_queue.hpp"

namespace graspd::logging {

class RtLogDrain {
 public:
  RtLogDrain(rt::RtLogQueue& queue, std::shared_ptr<spdlog::logger> logger) : queue_(queue), logger_(std::move(logger)) {}
  // Logs every waiting record; returns how many it logged.
  std::size_t drain();

 private:
  rt::RtLogQueue& queue_;
  std::shared_ptr<spdlog::logger> logger_;
  std::uint64_t dropped_reported_ = 0;
};

spdlog::level::level_enum toSpdlogLevel(rt::LogLevel level) noexcept;

}  // namespace graspd::logging
