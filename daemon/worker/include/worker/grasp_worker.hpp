// GraspWorker: graspd's lower-priority worker thread (design.md "Threads of graspd"). It runs the
// offline planner for a new goal, and while a grasp is held it keeps the robust contact forces
// current: whenever the loop's newest contacts have moved more than `resolve_distance`, the
// arm's orientation has turned more than `resolve_angle`, or the supervisor gives a new task
// state, it re-solves the force LP (warm-started) and hands the forces to the control loop
// through a ToRtBuffer. While a grasp is held it looks at the loop's snapshots just after the
// loop publishes each (WorkerSettings), so fresh contacts are solved without a poll's wait, and
// a job from the supervisor wakes it at once (rt::WakeupSignal).
// It never touches hardware.
//
// Thread contract: requestPlan / setForceTask / pollResult from ONE supervisor thread; all data
// crosses through rt/ queues and buffers (no locks shared with the loop). Lifecycle calls
// (start, stop) may block.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <thread>

#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"
#include "control/loop_interface.hpp"
#include "rt/spsc_queue.hpp"
#include "rt/triple_buffer.hpp"
#include "rt/wakeup_signal.hpp"
#include "worker/held_grasp_forces.hpp"

namespace graspd::worker {

struct WorkerSettings {
  // s between looks at the contacts when no grasp is held (and the longest wait for a job, which
  // wakes the worker at once: rt/wakeup_signal.hpp)
  double poll_period = 0.5e-3;
  // While a grasp is held the worker looks just after each of the loop's snapshots instead
  // (phase-locked to the loop, with nothing asked of the loop's side): new contacts wait for the
  // worker's wake-up, not for a poll period. loop_period: s, 1 / loop.rate_hz (nominal 1 ms).
  // snapshot_margin: s after the expected snapshot, nominal 50 µs: the loop's execution (8 µs
  // median) and part of its wake-up jitter. snapshot_retry: s between looks while an expected
  // snapshot is late, nominal 0.1 ms.
  double loop_period = 1e-3;
  double snapshot_margin = 50e-6;
  double snapshot_retry = 0.1e-3;
  double resolve_distance = 1e-3;  // m a contact may move before the forces are re-solved
  double resolve_angle = 0.035;    // rad the arm may turn before they are re-solved (2°)
  int nice = 5;                    // SCHED_OTHER niceness of the thread
};

// When the worker looks next (ns, CLOCK_MONOTONIC): holding (a force task set and a snapshot
// seen), just after the loop's next snapshot — the last one's time_ns plus loop_period and
// snapshot_margin — or snapshot_retry from now when that time has passed and no newer snapshot
// came; never later than poll_period from now, nor when not holding.
std::int64_t nextLookNs(const WorkerSettings& settings, bool holding, std::int64_t last_snapshot_ns,
                        std::int64_t now_ns) noexcept;

struct PlanAnswer {
  std::uint64_t goal_id = 0;  // the sequencer's number of the goal it was computed for
  std::string goal_name;      // that goal's id, as its sender named it
  config::PlannedGrasp plan;  // plan.result.cancelled: stopped by the goal's cancel token
  std::string error;          // the planner threw (a request it could not evaluate)
};

struct WorkerResult {
  std::shared_ptr<const PlanAnswer> plan;    // set for a finished plan
  std::shared_ptr<const ForceAnswer> forces; // set for a solved force problem
};

class GraspWorker {
 public:
  GraspWorker(const online::HandModel& hand, std::vector<double> torque_limits, WorkerSettings settings,
              rt::ToRtBuffer<control::ForceSetpoint>& to_loop,
              rt::FromRtBuffer<control::LoopSnapshot>& from_loop);
  ~GraspWorker();
  GraspWorker(const GraspWorker&) = delete;
  GraspWorker& operator=(const GraspWorker&) = delete;

  // Called on the worker thread after each answer is queued for pollResult (the supervisor's
  // wake-up). Set before start().
  void setAnswerListener(std::function<void()> listener) { on_answer_ = std::move(listener); }
  void start();
  void stop();

  // Supervisor thread. False when the queue is full (the caller retries next tick). `cancel`
  // stops the planner within one evaluation (an aborted or superseded goal, a shutdown); the
  // answer then says cancelled.
  [[nodiscard]] bool requestPlan(std::uint64_t goal_id, std::string goal_name,
                                 std::shared_ptr<const config::PlanRequest> request, planner::CancelToken cancel);
  // A task to keep solving (null: stop solving and leave the loop's forces as they are).
  [[nodiscard]] bool setForceTask(std::shared_ptr<const ForceTask> task);
  [[nodiscard]] bool pollResult(WorkerResult& out);

 private:
  struct Job {
    std::uint64_t goal_id = 0;
    std::shared_ptr<const std::string> goal_name;  // shared: a queue element copies without throwing
    planner::CancelToken cancel;
    std::shared_ptr<const config::PlanRequest> plan;
    std::shared_ptr<const ForceTask> task;
    bool is_task = false;
  };
  void run();
  void takeJobs();
  void solveIfNeeded();
  bool needsSolve(const control::LoopSnapshot& s) const;
  void deliver(const WorkerResult& result);
  bool queueJob(Job job);  // pushed and the worker woken; false when the queue is full

  HeldGraspForces forces_;
  WorkerSettings settings_;
  rt::ToRtBuffer<control::ForceSetpoint>& to_loop_;
  rt::FromRtBuffer<control::LoopSnapshot>& from_loop_;
  rt::SpscQueue<Job, 8> jobs_;
  rt::SpscQueue<WorkerResult, 64> results_;
  std::shared_ptr<const ForceTask> task_;
  control::LoopSnapshot snapshot_{};
  control::LoopSnapshot solved_{};  // the snapshot of the last solve
  std::uint64_t solved_task_ = 0;
  std::uint64_t generation_ = 0;
  std::function<void()> on_answer_;
  rt::WakeupSignal wakeup_;  // a job from the supervisor: taken at once
  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace graspd::worker
