// JobPool: a fixed set of threads that runs batches of independent, indexed jobs for the
// offline planner (the starts of stage 1, the stage-2 attempts, the finite differences of the
// deviated-contact margins). Fork–join only: run() returns when every job of its batch has
// run, and the pool's threads live exactly as long as the pool (planGrasp owns one per call),
// so nothing of it outlives a plan. The real-time library never uses it.
//
// Determinism: a job learns its index and the worker that runs it (for per-worker workspaces);
// callers write results by index and reduce them in index order, so what a batch computes
// does not depend on the thread count or on which thread ran which job.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "planner/online_types.hpp"

namespace graspd::planner {

class JobPool {
 public:
  using Job = std::function<void(int job, int worker)>;

  // `threads` ≥ 1 workers in all; the thread that calls run() is worker 0, so threads − 1
  // threads are started. 0 means one per core (std::thread::hardware_concurrency()).
  explicit JobPool(int threads);
  ~JobPool();
  JobPool(const JobPool&) = delete;
  JobPool& operator=(const JobPool&) = delete;

  int threads() const { return threads_; }

  // Runs job(k, worker) for every k in [0, count) and returns when all have finished; the
  // first exception a job threw is rethrown then (the other jobs still run). Called from
  // inside one of this pool's jobs, it runs the batch inline on that job's worker: nesting
  // never deadlocks, it just does not fan out twice.
  void run(int count, const Job& job);

 private:
  void workerLoop(int worker);
  void drain(int worker);

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const Job* job_ = nullptr;  // the batch being run, null between batches
  int count_ = 0, next_ = 0, finished_ = 0;
  long generation_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace graspd::planner
