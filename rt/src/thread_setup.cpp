// setUpRealtimeThread: each privilege tried, each outcome reported with its fix (see the
// header).
#include "rt/thread_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace graspd::rt {
namespace {

PrivilegeResult granted(std::string what) { return {std::move(what), true, 0, {}}; }

PrivilegeResult missing(std::string what, int error, const std::string& fix) {
  PrivilegeResult r{std::move(what), false, error, {}};
  r.message = std::string(std::strerror(error)) + " (errno " + std::to_string(error) + "); fix: " + fix;
  return r;
}

PrivilegeResult applyPriority(int priority) {
  const std::string what = "SCHED_FIFO priority " + std::to_string(priority);
  sched_param param{};
  param.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (rc == 0) return granted(what);
  return missing(what, rc,
                 "allow real-time priorities: under systemd LimitRTPRIO=" + std::to_string(priority) +
                     " (or AmbientCapabilities=CAP_SYS_NICE), in a shell `ulimit -r " +
                     std::to_string(priority) +
                     "` via /etc/security/limits.d; on kernels built with CONFIG_RT_GROUP_SCHED "
                     "the service's cgroup also needs cpu.rt_runtime_us > 0");
}

PrivilegeResult applyAffinity(int cpu) {
  const std::string what = "affinity cpu " + std::to_string(cpu);
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<std::size_t>(cpu), &set);
  const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
  if (rc == 0) return granted(what);
  return missing(what, rc, "choose a CPU in the process's allowed set (taskset -p, CPUAffinity= of the unit)");
}

PrivilegeResult applyMemoryLock() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // A sanitizer's shadow memory is terabytes of reserved address space: locking it all would
  // fail or take the machine's memory. Say so instead of pretending.
  return missing("mlockall", ENOTSUP, "not attempted in a sanitizer build; use a normal build");
#else
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return granted("mlockall");
  const int error = errno;
  return missing("mlockall", error,
                 "raise the locked-memory limit: under systemd LimitMEMLOCK=infinity (or "
                 "CAP_IPC_LOCK), in a shell `ulimit -l unlimited` via /etc/security/limits.d");
#endif
}

// Touches `bytes` of stack below this frame once, so later deep calls do not page-fault.
[[gnu::noinline]] void prefaultStack(std::size_t bytes) {
  constexpr std::size_t kChunk = 4096;
  unsigned char page[kChunk];
  for (std::size_t i = 0; i < kChunk; i += 256) page[i] = 0;
  asm volatile("" : : "r"(page) : "memory");  // the writes must happen: keep them observable
  if (bytes > kChunk) prefaultStack(bytes - kChunk);
}

}  // namespace

const char* toString(RealtimePolicy policy) noexcept {
  return policy == RealtimePolicy::Require ? "require" : "warn";
}

void validateRealtimeSettings(const RealtimeSettings& s) {
  if (s.priority < 1 || s.priority > 98)
    throw std::invalid_argument("priority must be in 1..98 (99 would starve the kernel's "
                                "watchdog threads), got " + std::to_string(s.priority));
  const long cpus = sysconf(_SC_NPROCESSORS_CONF);
  if (s.cpu < -1 || (s.cpu >= 0 && s.cpu >= cpus))
    throw std::invalid_argument("cpu must be -1 (no pinning) or 0.." + std::to_string(cpus - 1) +
                                ", got " + std::to_string(s.cpu));
  if (s.thread_name.size() > 15)
    throw std::invalid_argument("thread_name must be at most 15 characters, got '" + s.thread_name + "'");
  if (s.stack_prefault_bytes > kMaxStackPrefault)
    throw std::invalid_argument("stack_prefault_bytes must be at most " + std::to_string(kMaxStackPrefault));
}

RealtimeReport setUpRealtimeThread(const RealtimeSettings& s) {
  validateRealtimeSettings(s);
  RealtimeReport report;
  report.policy = s.policy;
  if (!s.thread_name.empty()) {
    const int rc = pthread_setname_np(pthread_self(), s.thread_name.c_str());
    report.results.push_back(rc == 0 ? granted("thread name " + s.thread_name)
                                     : missing("thread name " + s.thread_name, rc, "use ≤ 15 characters"));
  }
  if (s.cpu >= 0) report.results.push_back(applyAffinity(s.cpu));
  if (s.lock_memory) report.results.push_back(applyMemoryLock());
  if (s.stack_prefault_bytes > 0) {
    prefaultStack(s.stack_prefault_bytes);
    report.results.push_back(granted("stack prefault " + std::to_string(s.stack_prefault_bytes / 1024) + " KiB"));
  }
  // Timer slack (50 µs by default for normal threads) would delay every absolute-deadline wake.
  report.results.push_back(prctl(PR_SET_TIMERSLACK, 1UL) == 0 ? granted("timer slack 1 ns")
                                                              : missing("timer slack 1 ns", errno,
                                                                        "needs PR_SET_TIMERSLACK (Linux ≥ 2.6.28); without it wake-ups may be up to 50 µs late"));
  report.results.push_back(applyPriority(s.priority));
  report.refused = s.policy == RealtimePolicy::Require && !report.allGranted();
  return report;
}

bool RealtimeReport::allGranted() const {
  for (const auto& r : results)
    if (!r.granted) return false;
  return true;
}

std::vector<std::string> RealtimeReport::warnings() const {
  std::vector<std::string> lines;
  for (const auto& r : results)
    if (!r.granted) lines.push_back(r.what + ": " + r.message);
  return lines;
}

std::string RealtimeReport::summary() const {
  std::string text = std::string("policy ") + toString(policy) + (refused ? " (refused)" : "");
  for (const auto& r : results)
    text += ", " + r.what + (r.granted ? ": yes" : ": no (errno " + std::to_string(r.error) + ")");
  return text;
}

}  // namespace graspd::rt
