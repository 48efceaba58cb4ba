// graspd's worker thread; see grasp_worker.hpp.
#include "worker/grasp_worker.hpp"

#include <pthread.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "rt/monotonic_clock.hpp"

namespace graspd::worker {

namespace {
constexpr unsigned long kTimerSlackNs = 10'000;  // the worker's wake-ups may be this late, ns
}  // namespace

GraspWorker::GraspWorker(const online::HandModel& hand, std::vector<double> torque_limits,
                         WorkerSettings settings, rt::ToRtBuffer<control::ForceSetpoint>& to_loop,
                         rt::FromRtBuffer<control::LoopSnapshot>& from_loop)
    : forces_(hand, std::move(torque_limits)), settings_(settings), to_loop_(to_loop), from_loop_(from_loop) {}

GraspWorker::~GraspWorker() { stop(); }

void GraspWorker::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] {
    pthread_setname_np(pthread_self(), "graspd_worker");
    // SCHED_OTHER below the loop; a failure to renice only costs priority, so it is ignored.
    (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), settings_.nice);
    // The default 50 µs of timer slack would be the same again as the snapshot margin.
    (void)prctl(PR_SET_TIMERSLACK, kTimerSlackNs);
    run();
  });
}

void GraspWorker::stop() {
  if (!running_.exchange(false)) return;
  wakeup_.notifyFromNonRt();
  if (thread_.joinable()) thread_.join();
}

bool GraspWorker::requestPlan(std::uint64_t goal_id, std::string goal_name,
                              std::shared_ptr<const config::PlanRequest> request, planner::CancelToken cancel) {
  return queueJob(Job{goal_id, std::make_shared<const std::string>(std::move(goal_name)), std::move(cancel),
                      std::move(request), nullptr, false});
}

bool GraspWorker::setForceTask(std::shared_ptr<const ForceTask> task) {
  return queueJob(Job{0, {}, {}, nullptr, std::move(task), true});
}

bool GraspWorker::queueJob(Job job) {
  if (!jobs_.tryPush(std::move(job))) return false;
  wakeup_.notifyFromNonRt();
  return true;
}

bool GraspWorker::pollResult(WorkerResult& out) { return results_.tryPop(out); }

void GraspWorker::deliver(const WorkerResult& result) {
  // The supervisor takes answers at once (woken) and at least every 5 ms, and the queue holds 64:
  // a full queue means it is busy; wait for room rather than lose a plan or a force verdict.
  while (running_.load() && !results_.tryPush(result)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (on_answer_) on_answer_();
}

void GraspWorker::run() {
  while (running_.load(std::memory_order_relaxed)) {
    takeJobs();
    solveIfNeeded();
    const bool holding = task_ && snapshot_.cycle != 0;
    // Until the next look, or a job (which is taken at once).
    (void)wakeup_.waitUntilFromOwner(nextLookNs(settings_, holding, snapshot_.time_ns, rt::monotonicNowNs()));
  }
}

void GraspWorker::takeJobs() {
  Job job;
  while (jobs_.tryPop(job)) {
    if (job.is_task) {
      task_ = job.task;
      solved_task_ = 0;
      continue;
    }
    auto answer = std::make_shared<PlanAnswer>();
    answer->goal_id = job.goal_id;
    answer->goal_name = *job.goal_name;
    try {
      answer->plan = config::planRequest(*job.plan, job.cancel);
    } catch (const std::exception& e) {
      answer->error = e.what();
    }
    deliver(WorkerResult{answer, nullptr});
  }
}

std::int64_t nextLookNs(const WorkerSettings& settings, bool holding, std::int64_t last_snapshot_ns,
                        std::int64_t now_ns) noexcept {
  const auto ns = [](double s) { return static_cast<std::int64_t>(s * 1e9); };
  const std::int64_t poll = now_ns + ns(settings.poll_period);
  if (!holding) return poll;
  const std::int64_t expected = last_snapshot_ns + ns(settings.loop_period) + ns(settings.snapshot_margin);
  if (expected <= now_ns) return now_ns + ns(settings.snapshot_retry);
  return std::min(expected, poll);
}

bool GraspWorker::needsSolve(const control::LoopSnapshot& s) const {
  if (solved_task_ != task_->id) return true;
  for (int f = 0; f < s.finger_count; ++f) {
    const auto& a = s.fingers[static_cast<std::size_t>(f)].point;
    const auto& b = solved_.fingers[static_cast<std::size_t>(f)].point;
    if (s.fingers[static_cast<std::size_t>(f)].point_valid != solved_.fingers[static_cast<std::size_t>(f)].point_valid) return true;
    if (std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) > settings_.resolve_distance) return true;
  }
  const auto& p = s.arm.pose.orientation;
  const auto& q = solved_.arm.pose.orientation;
  const double dot = std::abs(p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3]);
  return 2.0 * std::acos(std::min(1.0, dot)) > settings_.resolve_angle;
}

void GraspWorker::solveIfNeeded() {
  if (!task_) return;
  if (!from_loop_.readFromNonRt(snapshot_) && solved_task_ == task_->id) return;
  if (snapshot_.cycle == 0 || !needsSolve(snapshot_)) return;
  auto answer = std::make_shared<ForceAnswer>(forces_.solve(*task_, snapshot_));
  answer->goal_id = task_->goal_id;
  answer->task_state = task_->task_state;
  solved_ = snapshot_;
  solved_task_ = task_->id;
  if (answer->applied) {
    control::ForceSetpoint setpoint;
    setpoint.generation = ++generation_;
    setpoint.task_id = task_->id;
    setpoint.finger_count = static_cast<int>(answer->forces.size());
    for (std::size_t f = 0; f < answer->forces.size(); ++f)
      setpoint.force[f] = {answer->forces[f].x(), answer->forces[f].y(), answer->forces[f].z()};
    setpoint.contact_time_ns = snapshot_.time_ns;
    setpoint.link_reference = snapshot_.joint_position;
    to_loop_.writeFromNonRt(setpoint);
    answer->setpoint_generation = setpoint.generation;
  }
  deliver(WorkerResult{nullptr, answer});
}

}  // namespace graspd::worker
