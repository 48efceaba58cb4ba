// What the tests of real-time set-up need to know and to take away, found out directly with
// pthreads and the kernel's capability calls (not through rt/thread_setup): whether this process
// may give a thread SCHED_FIFO, and how to make sure it may not.
#pragma once

#include <linux/capability.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <thread>

namespace graspd::testing {

// Whether a new thread of this process may run SCHED_FIFO at `priority`, tried on a probe thread.
inline bool fifoGrantable(int priority = 10) {
  bool granted = false;
  std::thread([&] {
    sched_param p{};
    p.sched_priority = priority;
    granted = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  }).join();
  return granted;
}

// The calling thread's scheduling policy (SCHED_OTHER, SCHED_FIFO, …).
inline int policyOfThisThread() {
  int policy = -1;
  sched_param p{};
  pthread_getschedparam(pthread_self(), &policy, &p);
  return policy;
}

// Takes CAP_SYS_NICE out of the calling thread's capability sets (capabilities are per thread
// on Linux, and threads it starts inherit them), so even root is refused a real-time priority.
// False when the kernel refused the call.
inline bool dropSysNiceOnThisThread() {
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[2]{};
  if (syscall(SYS_capget, &header, data) != 0) return false;
  data[CAP_SYS_NICE / 32].effective &= ~(1u << (CAP_SYS_NICE % 32));
  data[CAP_SYS_NICE / 32].permitted &= ~(1u << (CAP_SYS_NICE % 32));
  return syscall(SYS_capset, &header, data) == 0;
}

// RLIMIT_RTPRIO at 0 for the process while it lives (no real-time priority without CAP_SYS_NICE).
class NoRealtimePriorityLimit {
 public:
  NoRealtimePriorityLimit() {
    ok_ = getrlimit(RLIMIT_RTPRIO, &saved_) == 0;
    rlimit none = saved_;
    none.rlim_cur = 0;
    ok_ = ok_ && setrlimit(RLIMIT_RTPRIO, &none) == 0;
  }
  ~NoRealtimePriorityLimit() { setrlimit(RLIMIT_RTPRIO, &saved_); }
  NoRealtimePriorityLimit(const NoRealtimePriorityLimit&) = delete;
  NoRealtimePriorityLimit& operator=(const NoRealtimePriorityLimit&) = delete;
  bool ok() const { return ok_; }

 private:
  rlimit saved_{};
  bool ok_ = false;
};

}  // namespace graspd::testing
