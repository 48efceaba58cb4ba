// SpscQueue and TripleBuffer: semantics on one thread, and producer/consumer stress on two
// (this file is also built with ThreadSanitizer by tests/sanitizers/, where a data race fails).
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "rt/spsc_queue.hpp"
#include "rt/triple_buffer.hpp"

using graspd::rt::SpscQueue;
using graspd::rt::TripleBuffer;

namespace {

// A value whose parts must always agree: a torn read shows as a mismatch.
struct Stamped {
  std::uint64_t sequence = 0;
  std::uint64_t parts[7] = {};
  bool consistent() const {
    for (auto p : parts)
      if (p != sequence * 2654435761u) return false;
    return true;
  }
  static Stamped make(std::uint64_t s) {
    Stamped v;
    v.sequence = s;
    for (auto& p : v.parts) p = s * 2654435761u;
    return v;
  }
};

}  // namespace

TEST_CASE("SpscQueue keeps order and refuses exactly when full", "[rt]") {
  SpscQueue<int, 4> queue;
  int out = -1;
  CHECK_FALSE(queue.tryPop(out));
  for (int i = 0; i < 4; ++i) REQUIRE(queue.tryPush(i));
  CHECK_FALSE(queue.tryPush(99));  // capacity 4: the fifth is refused
  CHECK(queue.sizeApprox() == 4);
  for (int i = 0; i < 4; ++i) {
    REQUIRE(queue.tryPop(out));
    CHECK(out == i);
  }
  CHECK_FALSE(queue.tryPop(out));
  // Wrap-around many times.
  for (int i = 0; i < 1000; ++i) {
    REQUIRE(queue.tryPush(i));
    REQUIRE(queue.tryPop(out));
    REQUIRE(out == i);
  }
}

TEST_CASE("SpscQueue under producer/consumer stress delivers every element once, in order", "[rt][stress]") {
  constexpr std::uint64_t kCount = 200'000;
  SpscQueue<Stamped, 64> queue;
  std::thread producer([&] {
    for (std::uint64_t i = 1; i <= kCount;)
      if (queue.tryPush(Stamped::make(i))) ++i;
  });
  std::uint64_t expected = 1, torn = 0, out_of_order = 0;
  Stamped v;
  while (expected <= kCount) {
    if (!queue.tryPop(v)) continue;
    if (!v.consistent()) ++torn;
    if (v.sequence != expected) ++out_of_order;
    expected = v.sequence + 1;
  }
  producer.join();
  CHECK(torn == 0);
  CHECK(out_of_order == 0);
}

TEST_CASE("TripleBuffer returns the newest value and says whether it is new", "[rt]") {
  TripleBuffer<int> buffer(-1);
  int out = 0;
  CHECK_FALSE(buffer.read(out));
  CHECK(out == -1);
  buffer.write(1);
  buffer.write(2);
  buffer.write(3);
  CHECK(buffer.read(out));
  CHECK(out == 3);  // intermediate values are overwritten, never queued
  CHECK_FALSE(buffer.read(out));
  CHECK(out == 3);
  buffer.write(4);
  CHECK(buffer.readInPlace() == 4);
}

TEST_CASE("TripleBuffer under stress never tears and never goes backwards", "[rt][stress]") {
  constexpr std::uint64_t kCount = 300'000;
  TripleBuffer<Stamped> buffer;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= kCount; ++i) buffer.write(Stamped::make(i));
    done.store(true);
  });
  std::uint64_t last = 0, torn = 0, backwards = 0, fresh_reads = 0;
  Stamped v;
  while (!done.load() || last < kCount) {
    const bool fresh = buffer.read(v);
    if (!v.consistent()) ++torn;
    if (v.sequence < last) ++backwards;
    if (fresh) ++fresh_reads;
    last = v.sequence;
  }
  writer.join();
  CHECK(torn == 0);
  CHECK(backwards == 0);
  CHECK(last == kCount);  // the last write is always seen
  CHECK(fresh_reads >= 1);
}
