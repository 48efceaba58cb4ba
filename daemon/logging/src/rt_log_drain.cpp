// RtLogDrain: RtLogQueue → spdlog (see the header).
#include "logging/rt_log_drain.hpp"

namespace graspd::logging {

spdlog::level::level_enum toSpdlogLevel(rt::LogLevel level) noexcept {
  switch (level) {
    case rt::LogLevel::Debug: return spdlog::level::debug;
    case rt::LogLevel::Info: return spdlog::level::info;
    case rt::LogLevel::Warn: return spdlog::level::warn;
    case rt::LogLevel::Error: return spdlog::level::err;
  }
  return spdlog::level::info;
}

std::size_t RtLogDrain::drain() {
  std::size_t logged = 0;
  rt::RtLogRecord record;
  while (queue_.popFromNonRt(record)) {
    logger_->log(toSpdlogLevel(record.level), "[rt +{:.6f}s] {}", static_cast<double>(record.time_ns) * 1e-9, record.text);
    ++logged;
  }
  const std::uint64_t dropped = queue_.dropped();
  if (dropped != dropped_reported_) {
    logger_->warn("real-time log queue full: {} record(s) dropped", dropped - dropped_reported_);
    dropped_reported_ = dropped;
  }
  return logged;
}

}  // namespace graspd::logging
