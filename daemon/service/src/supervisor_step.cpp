// The supervisor's step: what graspd's supervisor thread does every 5 ms (grasp_service.hpp).
// Everything here is bounded by what it is given, not by what a client sends: goals arrive
// parsed (GoalIntakeThread), records are written elsewhere (RecordWriter), and each queue it
// reads has a fixed capacity.
#include <cstdio>

#include <spdlog/spdlog.h>

#include "logging/printable_text.hpp"
#include "logging/rt_log_drain.hpp"
#include "rt/monotonic_clock.hpp"
#include "service/grasp_service.hpp"
#include "service/systemd_notifier.hpp"
#include "service_settings.hpp"

namespace graspd::service {

namespace {

constexpr std::int64_t kLoopSilentNs = 200'000'000;   // no new snapshot this long: the loop is stuck
constexpr std::int64_t kResetWaitNs = 3'000'000'000;  // a reset waits this long for the devices
constexpr std::int64_t kNotifyLogIntervalNs = 1'000'000'000;  // undelivered sd_notify messages: one warning a second at most
constexpr int kGoalsPerStep = 16;  // intake answers per step: a burst waits (its intake fills and refuses), the step stays short

}  // namespace

void GraspService::publish(const ServiceEvent& event) {
  if (listener_ != nullptr) listener_->onEvent(event);
}

// A command refused after the adapter handed it over; its field is `kind` (graspd's state refused it).
void GraspService::publishCommandRefusal(CommandKind kind, const std::string& reason) {
  ServiceEvent e{ServiceEvent::Kind::CommandRejected, "", sequencer_->state(), sequencer_->outcome(), reason, "kind"};
  e.command = kind;
  publish(e);
}

void GraspService::takeCommands(std::int64_t now_ns) {
  CommandKind kind{};
  while (commands_.tryPop(kind)) {
    std::string refused;
    switch (kind) {
      case CommandKind::Abort: refused = sequencer_->abort(now_ns); break;
      case CommandKind::Release: refused = sequencer_->release(now_ns); break;
      case CommandKind::ConfirmEmpty: refused = sequencer_->confirmEmpty(now_ns); break;
      case CommandKind::Reset:
        if (sequencer_->state() != sequencer::GraspState::Fault) {
          refused = sequencer_->reset(now_ns);  // says why there is nothing to reset
        } else {
          // Recover the faulted drivers first; the loop's latch is cleared once all deliver.
          recoverDrivers();
          reset_deadline_ns_ = now_ns + kResetWaitNs;
        }
        break;
    }
    if (refused.empty()) {
      logger_->info("{} command taken ({})", toString(kind), sequencer::toString(sequencer_->state()));
      continue;
    }
    logger_->warn("{} refused: {}", toString(kind), refused);
    publishCommandRefusal(kind, refused);
  }
}

void GraspService::takeGoals(std::int64_t now_ns) {
  std::shared_ptr<const IntakeAnswer> answer;
  for (int k = 0; k < kGoalsPerStep && intake_->pollFromSupervisor(answer); ++k) {
    std::string refused = answer->refusal;
    std::string field = answer->field;
    if (answer->goal) {
      if (stopping_.load()) refused = "graspd is stopping";
      else {
        sequencer::GoalRefusal r = sequencer_->submit(*answer->goal, now_ns);
        refused = std::move(r.reason);
        field = std::move(r.field);
      }
    }
    const std::string id = logging::printable(answer->id);
    if (refused.empty()) {
      markGoalStart();
      logger_->info("goal {} accepted", id);
      publish({ServiceEvent::Kind::GoalAccepted, answer->id, sequencer_->state(), sequencer::Outcome::None, ""});
    } else {
      std::uint64_t held_back = 0;
      if (refusal_log_.allow(now_ns, held_back)) logger_->warn("goal {} rejected: {}", id, refused);
      if (held_back > 0) logger_->warn("… and {} more goals rejected in the second before (lines held back)", held_back);
      publish({ServiceEvent::Kind::GoalRejected, answer->id, sequencer_->state(), sequencer::Outcome::None, refused, field});
    }
  }
}

// A SIGHUP's configuration, applied between two steps, in IDLE only.
void GraspService::takeReload() {
  if (!reload_waiting_.exchange(false)) return;
  std::shared_ptr<const config::DaemonConfig> fresh;
  {
    std::lock_guard<std::mutex> lock(reload_mutex_);
    fresh = std::move(pending_reload_);
  }
  if (!fresh) return;
  std::string refused = sequencer_->reconfigure(sequencer::sequencerSettings(*fresh));
  if (refused.empty()) {
    config_.limits = fresh->limits;
    config_.timeouts = fresh->timeouts;
    config_.sequence = fresh->sequence;
    config_.uncertainty = fresh->uncertainty;
    config_.objects = fresh->objects;
    intake_->setConfigFromSupervisor(std::make_shared<const config::DaemonConfig>(config_));
    logger_->info("SIGHUP: configuration applied (limits, time-outs, sequence, uncertainty, objects)");
  } else {
    logger_->warn("SIGHUP: {}", refused);
  }
  publish({ServiceEvent::Kind::Reload, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), refused});
}

void GraspService::finishReset(std::int64_t now_ns) {
  if (reset_deadline_ns_ == 0) return;
  const bool delivering = snapshot_.hand_status == drivers::CycleStatus::Ok &&
                          snapshot_.arm_status == drivers::CycleStatus::Ok &&
                          snapshot_.tactile_status == drivers::CycleStatus::Ok;
  if (delivering) {
    reset_deadline_ns_ = 0;
    (void)sequencer_->reset(now_ns);
  } else if (now_ns > reset_deadline_ns_) {
    reset_deadline_ns_ = 0;
    const std::string why = std::string("reset refused: the devices do not deliver (hand ") +
                            drivers::toString(snapshot_.hand_status) + ", arm " + drivers::toString(snapshot_.arm_status) +
                            ", tactile " + drivers::toString(snapshot_.tactile_status) + ")";
    logger_->warn("{}", why);
    publishCommandRefusal(CommandKind::Reset, why);
  }
}

void GraspService::recoverDrivers() {
  const std::pair<drivers::DeviceKind, drivers::CycleStatus> statuses[] = {
      {drivers::DeviceKind::Hand, snapshot_.hand_status},
      {drivers::DeviceKind::Arm, snapshot_.arm_status},
      {drivers::DeviceKind::Tactile, snapshot_.tactile_status}};
  for (const auto& [kind, status] : statuses) {
    if (status != drivers::CycleStatus::Fault) continue;
    const std::string error = devices_->recover(kind);
    if (!error.empty()) logger_->error("reset: {}", error);
    else logger_->info("reset: {} driver recovered", drivers::toString(kind));
  }
}

void GraspService::armRequest(const sequencer::ArmRequest& request) {
  drivers::CycleStatus s = drivers::CycleStatus::Ok;
  switch (request.kind) {
    case sequencer::ArmRequest::Kind::None: return;
    case sequencer::ArmRequest::Kind::MoveTo: {
      const auto& p = request.pose.position;
      const Eigen::Vector3d target(p[0], p[1], p[2]);
      if ((target - config_.limits.workspace_center).norm() > config_.limits.workspace_radius) {
        logger_->error("arm command refused: target outside the workspace");
        s = drivers::CycleStatus::InvalidCommand;
        break;
      }
      s = devices_->arm().commandPose(request.pose, request.speed, request.angular_speed);
      break;
    }
    case sequencer::ArmRequest::Kind::Trajectory: {
      for (const drivers::TrajectoryPoint& point : request.trajectory) {
        const auto& p = point.pose.position;
        if ((Eigen::Vector3d(p[0], p[1], p[2]) - config_.limits.workspace_center).norm() > config_.limits.workspace_radius) {
          logger_->error("arm trajectory refused: a point outside the workspace");
          s = drivers::CycleStatus::InvalidCommand;
          break;
        }
      }
      if (s == drivers::CycleStatus::Ok) s = devices_->arm().commandTrajectory(request.trajectory);
      break;
    }
    case sequencer::ArmRequest::Kind::Stop: s = devices_->arm().stop(); break;
    case sequencer::ArmRequest::Kind::Hold: s = devices_->arm().hold(); break;
  }
  if (s != drivers::CycleStatus::Ok) logger_->warn("arm command not taken: {}", drivers::toString(s));
}

void GraspService::apply(const sequencer::SequencerActions& a) {
  if (a.loop) command_buffer_.writeFromNonRt(*a.loop);
  armRequest(a.arm);
  if (a.plan_request) {
    plan_cancel_ = planner::CancelToken::make();
    plan_goal_ = a.plan_goal;
    if (!worker_->requestPlan(a.plan_goal, sequencer_->goalId(), a.plan_request, plan_cancel_))
      logger_->error("worker queue full: plan dropped");
  }
  if (a.set_force_task && !worker_->setForceTask(a.force_task)) logger_->error("worker queue full: force task dropped");
  const std::string id = logging::printable(sequencer_->goalId());
  for (const std::string& e : a.events) {
    logger_->info("{}: {}", id, e);
    publish({ServiceEvent::Kind::Transition, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), e});
  }
  for (const std::string& r : a.refusals) {
    logger_->warn("{}: {}", id, r);
    publishCommandRefusal(CommandKind::Reset, r);  // the sequencer's only late refusal: a reset
  }
  if (a.dump_flight_recorder) {
    logger_->error("fault: {}", sequencer_->cause());
    if (!writer_->flightFromSupervisor(sequencer_->goalId(), sequencer_->cause(), deviceNotes()))
      logger_->error("the flight record of this fault is not written: {} records wait already", RecordWriter::kMaxQueued);
  }
  if (a.record) {  // the sequencer makes a goal's record exactly when the goal ends
    config::Json record = *a.record;
    addLoopAndDevices(record);
    if (!writer_->graspFromSupervisor(sequencer_->goalId(), std::move(record)))
      logger_->error("the grasp record of {} is not written: {} records wait already", id, RecordWriter::kMaxQueued);
    publish({ServiceEvent::Kind::Ended, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), sequencer_->cause()});
  }
  if (sequencer_->state() == sequencer::GraspState::Idle && last_state_ != sequencer::GraspState::Idle) {
    const std::string text = std::string(sequencer::toString(sequencer_->outcome())) +
                             (sequencer_->cause().empty() ? "" : ": " + sequencer_->cause());
    logger_->info("goal {} finished: {}", id, text);
    publish({ServiceEvent::Kind::Finished, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), text});
  }
}

void GraspService::takeWrittenRecords() {
  WrittenRecord w;
  while (writer_->pollFromSupervisor(w)) {
    if (!w.error.empty()) {
      logger_->error("cannot write a record: {}", w.error);
      continue;
    }
    const bool flight = w.kind == WrittenRecord::Kind::Flight;
    if (flight) logger_->error("flight record {}", w.path);
    publish({flight ? ServiceEvent::Kind::Fault : ServiceEvent::Kind::Record, w.goal_id, sequencer_->state(),
             sequencer_->outcome(), w.path});
  }
}

void GraspService::takeWorkerResults(std::vector<worker::WorkerResult>& results) {
  worker::WorkerResult result;
  while (worker_->pollResult(result)) {
    // A plan is only for the goal that still waits for it, and only under that goal's id.
    if (result.plan && (result.plan->goal_id != plan_goal_ || sequencer_->state() != sequencer::GraspState::Planning ||
                        result.plan->plan.result.cancelled)) {
      logger_->info("plan of goal {} dropped: that goal no longer waits for it", logging::printable(result.plan->goal_name));
      continue;
    }
    results.push_back(result);
    if (listener_ == nullptr) continue;
    if (result.plan) listener_->onPlan(result.plan->goal_name, *result.plan);
    if (result.forces) listener_->onForces(result.forces->goal_id, result.forces->task_state, *result.forces);
  }
}

// A loop that publishes nothing: the arm is stopped and the grasp faults, once per stall.
void GraspService::watchLoop(std::int64_t now_ns) {
  const std::int64_t silent = now_ns - last_snapshot_ns_;
  if (silent <= kLoopSilentNs) {
    loop_stuck_ = false;
    return;
  }
  if (loop_stuck_) return;
  loop_stuck_ = true;
  stuck_cause_ = "loop_stuck: the control loop published nothing for " + std::to_string(silent / 1'000'000) + " ms";
  logger_->error("{}; the arm is stopped", stuck_cause_);
  (void)devices_->arm().stop();
}

void GraspService::notifySystemd(std::int64_t now_ns) {
  if (!options_.notify_systemd) return;
  if (sequencer_->state() != last_state_) notifier_->status(std::string(sequencer::toString(sequencer_->state())) +
                                                            (sequencer_->goalId().empty() ? "" : " " + logging::printable(sequencer_->goalId())));
  // Messages systemd did not take (its socket's queue full, or the socket gone): said at most
  // once a second, since a systemd that does not read would otherwise be told every tick.
  if (notifier_->dropped() != notify_dropped_logged_ && now_ns >= next_notify_log_ns_) {
    logger_->warn("systemd did not take {} notifications (its socket full or gone); graspd went on without waiting",
                  notifier_->dropped() - notify_dropped_logged_);
    notify_dropped_logged_ = notifier_->dropped();
    next_notify_log_ns_ = now_ns + kNotifyLogIntervalNs;
  }
  const auto interval = notifier_->watchdogInterval();
  if (interval.count() == 0) return;
  // Ping only while both heartbeats are fresh: the loop's (a new snapshot in this very step: the
  // loop publishes every cycle, so a live loop gives each step one; a snapshot merely new since
  // the last ping may be a quarter interval old, and a stalled loop's last one was pinged up to
  // 0.1 s into the stall) and the supervisor's own (its previous step began less than a quarter
  // interval ago).
  const std::int64_t quarter = interval.count() * 1000 / 4;
  const bool supervisor_fresh = now_ns - last_step_ns_ < quarter;
  const bool loop_fresh = snapshot_.cycle != last_heartbeat_ && last_snapshot_ns_ == now_ns;
  if (loop_fresh && supervisor_fresh && now_ns - last_watchdog_ns_ >= quarter) {
    notifier_->watchdog();
    last_watchdog_ns_ = now_ns;
    last_heartbeat_ = snapshot_.cycle;
  }
}

void GraspService::superviseOnce(std::int64_t now_ns) {
  logging::RtLogDrain(rt_log_, logger_).drain();
  if (supervisor_snapshots_.readFromNonRt(snapshot_)) last_snapshot_ns_ = now_ns;
  watchLoop(now_ns);
  takeCommands(now_ns);
  takeGoals(now_ns);
  takeReload();
  finishReset(now_ns);
  std::vector<worker::WorkerResult> results;
  takeWorkerResults(results);
  if (snapshot_.fault == control::LoopFault::None) {
    fault_description_.clear();
  } else if (fault_description_.empty()) {
    fault_description_ = faultDescription();
    refreshDeviceHealth(now_ns);  // the status shows the devices as they were at the fault
  }
  if (now_ns >= next_health_ns_) refreshDeviceHealth(now_ns);
  sequencer::SequencerInputs in{now_ns, &snapshot_, nullptr, nullptr, &fault_description_, loop_stuck_ ? &stuck_cause_ : nullptr};
  std::size_t next = 0;
  do {  // one step per worker answer, so none is lost
    in.plan = nullptr;
    in.forces = nullptr;
    if (next < results.size()) {
      in.plan = results[next].plan.get();
      in.forces = results[next].forces.get();
    }
    apply(sequencer_->step(in));
    notifySystemd(now_ns);
    last_state_ = sequencer_->state();
  } while (++next < results.size());
  afterStep(now_ns);
}

// What follows a step: a stale plan cancelled, the state file, the status.
void GraspService::afterStep(std::int64_t now_ns) {
  if (sequencer_->state() != sequencer::GraspState::Planning && plan_cancel_.cancelled() == false && plan_goal_ != 0) {
    plan_cancel_.cancel();  // the goal that waited for it ended (abort, fault, time-out)
    plan_goal_ = 0;
  }
  const GraspStateRecord record = stateRecord();
  const std::string text = graspStateJson(record).dump();
  if (text != last_state_file_) {
    last_state_file_ = text;
    writer_->stateFromSupervisor(record);
  }
  takeWrittenRecords();
  publishStatus();
  last_step_ns_ = now_ns;
  step_times_.record(rt::monotonicNowNs() - now_ns);
}

void GraspService::publishStatus() {
  std::lock_guard<std::mutex> lock(status_mutex_);
  status_.state = sequencer_->state();
  status_.outcome = sequencer_->outcome();
  status_.goal_id = sequencer_->goalId();
  status_.cause = sequencer_->cause();
  status_.task_state = sequencer_->taskState();
  status_.loop = snapshot_;
  status_.wake_latency = clock_->wakeLatency().stats();
  status_.execution = clock_->execution().stats();
  status_.overruns = clock_->overruns();
  status_.missed_deadlines = clock_->missedDeadlines();
  status_.cycles = clock_->cycles();
  status_.devices = devices_health_;
  status_.goal_loop = goalLoopStats();
}

}  // namespace graspd::service
