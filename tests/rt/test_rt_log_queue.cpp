// The RT-safe log queue: formatted on the loop without allocation, drained into spdlog in order,
// a full queue drops and counts (and the drain says so once).
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <spdlog/sinks/ostream_sink.h>

#include "logging/rt_log_drain.hpp"
#include "rt/rt_log_queue.hpp"
#include "support/allocation_guard.hpp"

using graspd::rt::LogLevel;
using graspd::rt::RtLogQueue;

TEST_CASE("RtLogQueue formats without allocating and drains into spdlog in order", "[rt][realtime]") {
  auto queue = std::make_unique<RtLogQueue>();
  {
    graspd::testing::AllocationGuard guard;
    CHECK(queue->logFromRt(LogLevel::Warn, "finger %d stopped at %.3f rad (%s)", 2, 0.7854, "tactile"));
    CHECK(queue->logFromRt(LogLevel::Info, "cycle %llu", 1234ULL));
    CHECK(guard.allocations() == 0);
  }
  std::ostringstream text;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(text);
  auto logger = std::make_shared<spdlog::logger>("test", sink);
  logger->set_pattern("%l %v");
  graspd::logging::RtLogDrain drain(*queue, logger);
  CHECK(drain.drain() == 2);
  const std::string out = text.str();
  CHECK_THAT(out, Catch::Contains("warning [rt +") && Catch::Contains("finger 2 stopped at 0.785 rad (tactile)"));
  CHECK(out.find("finger 2") < out.find("cycle 1234"));
  CHECK(drain.drain() == 0);
}

TEST_CASE("RtLogQueue truncates long messages and counts what a full queue drops", "[rt]") {
  auto queue = std::make_unique<RtLogQueue>();
  const std::string long_text(500, 'x');
  CHECK(queue->logFromRt(LogLevel::Info, "%s", long_text.c_str()));
  graspd::rt::RtLogRecord record;
  REQUIRE(queue->popFromNonRt(record));
  CHECK(std::string(record.text).size() == graspd::rt::RtLogRecord::kTextBytes - 1);
  CHECK_THAT(std::string(record.text), Catch::EndsWith("..."));
  for (std::size_t i = 0; i < RtLogQueue::kCapacity; ++i) REQUIRE(queue->logFromRt(LogLevel::Debug, "%zu", i));
  CHECK_FALSE(queue->logFromRt(LogLevel::Debug, "one too many"));
  CHECK_FALSE(queue->logFromRt(LogLevel::Debug, "two too many"));
  CHECK(queue->dropped() == 2);
  std::ostringstream text;
  auto logger = std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::ostream_sink_mt>(text));
  graspd::logging::RtLogDrain drain(*queue, logger);
  CHECK(drain.drain() == RtLogQueue::kCapacity);
  CHECK_THAT(text.str(), Catch::Contains("2 record(s) dropped"));
}
