// When the worker looks at the loop's snapshots (worker::nextLookNs, grasp_worker.hpp): while a
// grasp is held, just after the loop's next snapshot, again soon while that one is late, and
// never later than a poll period; otherwise every poll period. The times are worked by hand from
// the nominal settings: a 1 ms loop, a 50 µs margin, a 0.1 ms retry, a 0.5 ms poll.
#include <catch2/catch.hpp>

#include "worker/grasp_worker.hpp"

namespace {

using graspd::worker::nextLookNs;
using graspd::worker::WorkerSettings;

constexpr std::int64_t kUs = 1'000;
constexpr std::int64_t kT0 = 7'000'000'000;  // a snapshot's time_ns, on CLOCK_MONOTONIC

}  // namespace

TEST_CASE("Holding, the worker looks 50 µs after the loop's next snapshot, capped at a poll period") {
  const WorkerSettings s;
  // Right after a snapshot at T0: the next comes at T0 + 1 ms, but the jobs are looked at
  // within the 0.5 ms poll, at T0 + 20 µs + 0.5 ms.
  CHECK(nextLookNs(s, true, kT0, kT0 + 20 * kUs) == kT0 + 520 * kUs);
  // From there the poll (T0 + 1.02 ms) still comes first; from that look, T0 + 1 ms + 50 µs.
  CHECK(nextLookNs(s, true, kT0, kT0 + 520 * kUs) == kT0 + 1020 * kUs);
  CHECK(nextLookNs(s, true, kT0, kT0 + 1020 * kUs) == kT0 + 1050 * kUs);
  CHECK(nextLookNs(s, true, kT0, kT0 + 1049 * kUs) == kT0 + 1050 * kUs);
}

TEST_CASE("Holding, a snapshot that is late is looked for again every 0.1 ms") {
  const WorkerSettings s;
  CHECK(nextLookNs(s, true, kT0, kT0 + 1050 * kUs) == kT0 + 1150 * kUs);
  CHECK(nextLookNs(s, true, kT0, kT0 + 1300 * kUs) == kT0 + 1400 * kUs);
}

TEST_CASE("Not holding, the worker looks every poll period whatever the snapshots") {
  const WorkerSettings s;
  CHECK(nextLookNs(s, false, kT0, kT0 + 20 * kUs) == kT0 + 520 * kUs);
  CHECK(nextLookNs(s, false, kT0, kT0 + 5000 * kUs) == kT0 + 5500 * kUs);
}

TEST_CASE("A 500 Hz loop and a 2 ms poll move the look with them") {
  WorkerSettings s;
  s.loop_period = 2e-3;
  s.poll_period = 2e-3;
  CHECK(nextLookNs(s, true, kT0, kT0 + 100 * kUs) == kT0 + 2050 * kUs);
  CHECK(nextLookNs(s, true, kT0, kT0 + 2100 * kUs) == kT0 + 2200 * kUs);
}
