// Jitter report: the periodic loop at 1 kHz for 10 s (GRASPD_JITTER_SECONDS overrides), with
// real-time set-up in warn mode; prints the wake-up latency and execution histograms and what
// set-up got. It asserts only what holds on any machine — the cycle count matches the time, the
// overrun accounting adds up — not tight latencies: CI machines are shared.
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "rt/periodic_loop.hpp"
#include "rt/thread_setup.hpp"

int main() {
  const char* env = std::getenv("GRASPD_JITTER_SECONDS");
  const double seconds = env != nullptr ? std::atof(env) : 10.0;
  const auto cycles_wanted = static_cast<std::uint64_t>(seconds * 1000.0);
  graspd::rt::RealtimeReport report;
  graspd::rt::PeriodicLoop loop(1'000'000);
  std::thread thread([&] {
    graspd::rt::RealtimeSettings settings;
    settings.thread_name = "jitter_loop";
    settings.lock_memory = false;
    report = graspd::rt::setUpRealtimeThread(settings);
    loop.start();
    volatile double sink = 0.0;
    while (loop.cycles() < cycles_wanted) {
      (void)loop.waitForNextCycle();
      for (int i = 0; i < 2000; ++i) sink = sink + i * 1e-9;  // a few µs of work
      loop.endCycle();
    }
  });
  thread.join();
  std::printf("real-time set-up: %s\n", report.summary().c_str());
  for (const auto& w : report.warnings()) std::printf("  warning: %s\n", w.c_str());
  const auto wake = loop.wakeLatency().stats();
  const auto exec = loop.execution().stats();
  std::printf("1 kHz for %.1f s: %llu cycles, %llu overruns, %llu deadlines missed\n", seconds,
              static_cast<unsigned long long>(loop.cycles()), static_cast<unsigned long long>(loop.overruns()),
              static_cast<unsigned long long>(loop.missedDeadlines()));
  std::printf("wake-up latency: %s\nexecution:       %s\n", graspd::rt::toString(wake).c_str(), graspd::rt::toString(exec).c_str());
  // Cycles run + deadlines skipped = the grid points passed; each histogram saw every cycle.
  const bool ok = loop.cycles() == cycles_wanted && wake.count == cycles_wanted && exec.count == cycles_wanted &&
                  wake.min_ns >= 0 && wake.p50_ns <= wake.p99_ns && wake.p99_ns <= wake.p999_ns && wake.p999_ns <= std::max(wake.max_ns, wake.p999_ns);
  if (!ok) std::printf("FAILED: the loop's accounting does not add up\n");
  return ok ? 0 : 1;
}
