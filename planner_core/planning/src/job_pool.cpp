// Fork–join job pool of the offline planner; see job_pool.hpp.
#include "planner/job_pool.hpp"

#include <algorithm>

#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

namespace {
// The pool and worker of the job this thread is running, if any (for inline nesting).
thread_local const JobPool* running_pool = nullptr;
thread_local int running_worker = 0;
}  // namespace

JobPool::JobPool(int threads) {
  if (threads < 0) throw InvalidInput("threads", "must be ≥ 0 (0: one per core)");
  threads_ =
      threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  for (int w = 1; w < threads_; ++w) workers_.emplace_back([this, w] { workerLoop(w); });
}

JobPool::~JobPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

// Takes jobs of the current batch until none is left; called with the batch published.
void JobPool::drain(int worker) {
  std::unique_lock lock(mutex_);
  while (job_ && next_ < count_) {
    const int k = next_++;
    const Job& job = *job_;
    lock.unlock();
    std::exception_ptr error;
    running_pool = this;
    running_worker = worker;
    try {
      job(k, worker);
    } catch (...) {
      error = std::current_exception();
    }
    running_pool = nullptr;
    lock.lock();
    if (error && !error_) error_ = error;
    if (++finished_ == count_) done_.notify_all();
  }
}

void JobPool::workerLoop(int worker) {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || (job_ && generation_ != seen); });
      if (stopping_) return;
      seen = generation_;
    }
    drain(worker);
  }
}

void JobPool::run(int count, const Job& job) {
  if (count <= 0) return;
  if (running_pool == this || threads_ == 1 || count == 1) {
    // Inline: nested in one of our jobs, or nothing to share out.
    const int worker = running_pool == this ? running_worker : 0;
    for (int k = 0; k < count; ++k) job(k, worker);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    job_ = &job;
    count_ = count;
    next_ = finished_ = 0;
    error_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return finished_ == count_; });
    job_ = nullptr;
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace graspd::planner
