// Real-time set-up of the calling thread: SCHED_FIFO priority, CPU affinity, locked memory
// (mlockall), a prefaulted stack and a thread name — with a policy like libfranka's
// RealtimeConfig. Require: refuse (report.refused) unless every requested privilege was
// granted. Warn: run anyway, and the report says, once per missing privilege, what failed
// (errno and its text) and how to grant it (LimitRTPRIO, LimitMEMLOCK, CAP_SYS_NICE,
// CONFIG_RT_GROUP_SCHED). The report is what graspd logs and publishes.
//
// A lifecycle call (not for the loop's cycle): it may allocate, and it throws
// std::invalid_argument naming the field for settings that are wrong whatever the privileges
// (priority outside 1–98, a CPU the machine does not have, a name longer than 15 characters).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace graspd::rt {

enum class RealtimePolicy { Require, Warn };
const char* toString(RealtimePolicy policy) noexcept;

struct RealtimeSettings {
  RealtimePolicy policy = RealtimePolicy::Warn;
  // SCHED_FIFO priority, 1–98. 80 by default: above the kernel's threaded IRQs (50) and below
  // the watchdog/migration threads (99), which must never be starved.
  int priority = 80;
  // CPU to pin the thread to; −1 leaves the affinity alone.
  int cpu = -1;
  // mlockall(MCL_CURRENT | MCL_FUTURE): no page faults on the loop's memory.
  bool lock_memory = true;
  // Bytes of stack touched once so the first deep call does not fault (≤ kMaxStackPrefault).
  std::size_t stack_prefault_bytes = 256 * 1024;
  // pthread name (≤ 15 characters; empty leaves it).
  std::string thread_name;
};

inline constexpr std::size_t kMaxStackPrefault = 1024 * 1024;

struct PrivilegeResult {
  std::string what;     // "SCHED_FIFO priority 80", "mlockall", "affinity cpu 1", …
  bool granted = false;
  int error = 0;        // errno when not granted
  std::string message;  // errno text and the fix, empty when granted
};

struct RealtimeReport {
  RealtimePolicy policy = RealtimePolicy::Warn;
  std::vector<PrivilegeResult> results;
  bool refused = false;  // Require and something was not granted: do not run the loop

  bool allGranted() const;
  // One line per privilege not granted ("mlockall: Cannot allocate memory (errno 12); fix: …").
  std::vector<std::string> warnings() const;
  // "SCHED_FIFO 80: yes, cpu 1: yes, mlockall: no (errno 1), …"
  std::string summary() const;
};

// Applies the settings to the calling thread and reports what it got.
RealtimeReport setUpRealtimeThread(const RealtimeSettings& settings);

// Checks the settings without applying them (throws std::invalid_argument naming the field).
void validateRealtimeSettings(const RealtimeSettings& settings);

}  // namespace graspd::rt
