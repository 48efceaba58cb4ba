// The graspd process without its main(); see grasp_service.hpp.
#include "service/grasp_service.hpp"

#include <chrono>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "control/fault_description.hpp"
#include "logging/rt_log_drain.hpp"
#include "records/record_directory.hpp"
#include "rt/monotonic_clock.hpp"
#include "service/systemd_notifier.hpp"
#include "service_settings.hpp"

namespace graspd::service {

namespace {

constexpr std::int64_t kSupervisorPeriodNs = 5'000'000;  // the sequencer's 200 Hz tick
constexpr std::int64_t kLoopSilentNs = 200'000'000;      // no new snapshot this long: the loop is stuck
constexpr std::int64_t kResetWaitNs = 3'000'000'000;     // a reset waits this long for the devices

std::vector<std::string> stateNames() {
  std::vector<std::string> names;
  for (int s = 0; s <= static_cast<int>(sequencer::GraspState::Fault); ++s)
    names.emplace_back(sequencer::toString(static_cast<sequencer::GraspState>(s)));
  return names;
}

constexpr std::int64_t kHealthPeriodNs = 50'000'000;   // device health refreshed at 20 Hz

void sleepNs(std::int64_t ns) { std::this_thread::sleep_for(std::chrono::nanoseconds(ns)); }

std::vector<std::string> jointNames(const config::HandConfig& hand) {
  std::vector<std::string> names;
  for (int f = 0; f < hand.model.fingerCount(); ++f)
    for (int k = 0; k < hand.model.fingers[f].actuated_count; ++k)
      names.push_back(hand.model.finger_names[static_cast<std::size_t>(f)] + "." + hand.joints[static_cast<std::size_t>(k)].name);
  return names;
}

DeviceState stateOf(const drivers::DriverDiagnostics& d, drivers::CycleStatus status) {
  if (!d.connected) return DeviceState::Disconnected;
  if (status == drivers::CycleStatus::Fault || !d.fault.empty()) return DeviceState::Fault;
  return status == drivers::CycleStatus::Ok ? DeviceState::Ok : DeviceState::Stale;
}

}  // namespace

const char* toString(DeviceState state) noexcept {
  switch (state) {
    case DeviceState::Ok: return "ok";
    case DeviceState::Stale: return "stale";
    case DeviceState::Fault: return "fault";
    case DeviceState::Disconnected: return "disconnected";
  }
  return "unknown";
}

GraspService::GraspService(config::DaemonConfig config, ServiceOptions options, std::shared_ptr<spdlog::logger> logger)
    : config_(std::move(config)), options_(options), logger_(std::move(logger)) {
  rt::validateRealtimeSettings(loopRealtime(config_));
  devices_ = std::make_unique<DeviceSet>(config_, pluginSearchPath(config_));
  recorder_ = std::make_unique<control::FlightRecorder>(static_cast<std::size_t>(config_.loop.flight_recorder_cycles));
  control::LoopChannels channels{&command_buffer_, &force_buffer_, &supervisor_snapshots_, &worker_snapshots_,
                                 &status_snapshots_, recorder_.get(), &rt_log_};
  loop_ = std::make_unique<control::ControlLoop>(
      config_.hand.model, jointStiffness(config_.hand), jointTorqueLimits(config_.hand), *config_.hand.fingertip_cloud,
      loopSettings(config_), control::LoopDrivers{&devices_->hand(), &devices_->tactile(), &devices_->arm()}, channels);
  clock_ = std::make_unique<rt::PeriodicLoop>(static_cast<std::int64_t>(1e9 / config_.loop.rate_hz));
  worker_ = std::make_unique<worker::GraspWorker>(config_.hand.model, forceTorqueLimits(config_),
                                                  workerSettings(config_), force_buffer_, worker_snapshots_);
  sequencer_ = std::make_unique<sequencer::GraspSequencer>(sequencer::sequencerSettings(config_), config_.hand);
  records_ = std::make_unique<records::RecordDirectory>(config_.record_directory, config_.flight_records_kept);
  notifier_ = std::make_unique<SystemdNotifier>();
  joint_names_ = jointNames(config_.hand);
}

GraspService::~GraspService() {
  stopThreads();
  if (devices_) devices_->shutdown();
}

const std::string& GraspService::recordDirectory() const { return records_->path(); }

void GraspService::loopThread() {
  realtime_ = rt::setUpRealtimeThread(loopRealtime(config_));
  if (realtime_.refused) {
    realtime_error_ = realtime_.summary();
    loop_started_.store(true);
    return;
  }
  loop_started_.store(true);
  clock_->run(loop_running_, [this](const rt::CycleTiming& t) {
    loop_->cycle(t.wake_ns, t.missed_before, t.wake_ns - t.deadline_ns);
  });
}

void GraspService::start() {
  if (const std::string error = devices_->activate(); !error.empty()) throw std::runtime_error(error);
  for (const std::string& note : devices_->activationNotes()) logger_->info("{}", note);
  worker_->start();
  loop_running_.store(true);
  loop_thread_ = std::thread([this] { loopThread(); });
  while (!loop_started_.load()) sleepNs(1'000'000);
  if (!realtime_error_.empty()) {
    stopThreads();
    throw std::runtime_error("loop.realtime is \"require\" and " + realtime_error_);
  }
  for (const std::string& w : realtime_.warnings()) logger_->warn("real time: {}", w);
  logger_->info("control loop: {} at {} Hz", realtime_.summary(), config_.loop.rate_hz);
  const std::int64_t deadline = rt::monotonicNowNs() + static_cast<std::int64_t>(options_.startup_timeout * 1e9);
  while (true) {
    (void)supervisor_snapshots_.readFromNonRt(snapshot_);
    const bool flowing = snapshot_.hand_status == drivers::CycleStatus::Ok &&
                         snapshot_.arm_status == drivers::CycleStatus::Ok &&
                         snapshot_.tactile_status == drivers::CycleStatus::Ok && snapshot_.hand_ready;
    if (flowing && snapshot_.cycle > 0) break;
    // A device that delivers samples outside its model: graspd starts, in FAULT naming the
    // sample (the sequencer's first step), so the operator sees why over DDS; no command is sent.
    if (snapshot_.fault == control::LoopFault::BadSample) {
      logger_->error("start-up: {}", control::describeFault(snapshot_.fault, snapshot_.fault_detail, joint_names_));
      break;
    }
    if (rt::monotonicNowNs() > deadline) {
      const std::string why = std::string("hand ") + drivers::toString(snapshot_.hand_status) + ", arm " +
                              drivers::toString(snapshot_.arm_status) + ", tactile " +
                              drivers::toString(snapshot_.tactile_status);
      stopThreads();
      throw std::runtime_error("the drivers delivered no data within the start-up time-out (" + why + ")");
    }
    sleepNs(2'000'000);
  }
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.ready = true;
    status_.realtime = realtime_.summary();
    status_.loop = snapshot_;
  }
  if (options_.notify_systemd) notifier_->ready("IDLE");
  logger_->info("graspd ready: drivers active, control loop ticking");
}

void GraspService::stopThreads() {
  if (loop_running_.exchange(false) && loop_thread_.joinable()) loop_thread_.join();
  if (loop_thread_.joinable()) loop_thread_.join();
  if (worker_) worker_->stop();
}

bool GraspService::submitGoal(GoalRequest goal) {
  return inbox_.tryPush(InboxItem{std::make_shared<const GoalRequest>(std::move(goal)), CommandKind::Abort});
}

bool GraspService::command(CommandKind kind) { return inbox_.tryPush(InboxItem{nullptr, kind}); }

ServiceStatus GraspService::status() const {
  std::lock_guard<std::mutex> lock(status_mutex_);
  return status_;
}

std::string GraspService::requestReload() {
  if (sequencer_->state() != sequencer::GraspState::Idle && sequencer_->state() != sequencer::GraspState::Fault)
    return "reload refused: a grasp is running (state " + std::string(sequencer::toString(sequencer_->state())) + ")";
  try {
    const config::DaemonConfig fresh = config::loadDaemonConfig(config_.path);
    sequencer_ = std::make_unique<sequencer::GraspSequencer>(sequencer::sequencerSettings(fresh), config_.hand);
    config_.limits = fresh.limits;
    config_.timeouts = fresh.timeouts;
    config_.sequence = fresh.sequence;
    config_.uncertainty = fresh.uncertainty;
    config_.objects = fresh.objects;
    return "";
  } catch (const std::exception& e) {
    return std::string("reload refused: ") + e.what();
  }
}

void GraspService::publish(const ServiceEvent& event) {
  if (listener_ != nullptr) listener_->onEvent(event);
}

void GraspService::takeInbox(std::int64_t now_ns) {
  InboxItem item;
  while (inbox_.tryPop(item)) {
    if (!item.goal) {
      std::string refused;
      if (item.command == CommandKind::Abort) sequencer_->abort(now_ns);
      if (item.command == CommandKind::Release) sequencer_->release(now_ns);
      if (item.command == CommandKind::Reset) {
        if (sequencer_->state() != sequencer::GraspState::Fault) {
          refused = sequencer_->reset(now_ns);  // says why there is nothing to reset
        } else {
          // Recover the faulted drivers first; the loop's latch is cleared once all deliver.
          recoverDrivers();
          reset_deadline_ns_ = now_ns + kResetWaitNs;
        }
      }
      if (!refused.empty()) publish({ServiceEvent::Kind::CommandRejected, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), refused});
      continue;
    }
    GoalRequest request = *item.goal;
    if (request.id.empty()) request.id = "goal-" + std::to_string(goal_counter_ + 1);
    std::string refused;
    try {
      refused = sequencer_->submit(parseGoal(request, config_), now_ns);
    } catch (const std::exception& e) {
      refused = e.what();
    }
    if (refused.empty()) {
      ++goal_counter_;
      markGoalStart();
      logger_->info("goal {} accepted", request.id);
      publish({ServiceEvent::Kind::GoalAccepted, request.id, sequencer_->state(), sequencer::Outcome::None, ""});
    } else {
      logger_->warn("goal {} rejected: {}", request.id, refused);
      publish({ServiceEvent::Kind::GoalRejected, request.id, sequencer_->state(), sequencer::Outcome::None, refused});
    }
  }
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
    publish({ServiceEvent::Kind::CommandRejected, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), why});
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
  if (a.plan_request && !worker_->requestPlan(a.plan_goal, a.plan_request)) logger_->error("worker queue full: plan dropped");
  if (a.set_force_task && !worker_->setForceTask(a.force_task)) logger_->error("worker queue full: force task dropped");
  for (const std::string& e : a.events) {
    logger_->info("{}: {}", sequencer_->goalId(), e);
    publish({ServiceEvent::Kind::Transition, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), e});
  }
  if (a.dump_flight_recorder) {
    try {
      const std::string path = records_->writeFlightRecord(recorder_->copyFromNonRt(), sequencer_->cause(), stateNames(), deviceNotes());
      logger_->error("fault: {}; flight record {}", sequencer_->cause(), path);
      publish({ServiceEvent::Kind::Fault, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), path});
    } catch (const std::exception& e) {
      logger_->error("cannot write the flight record: {}", e.what());
    }
  }
  if (a.record) {
    try {
      config::Json record = *a.record;
      addLoopAndDevices(record);
      const std::string path = records_->writeGraspRecord(record, sequencer_->goalId());
      publish({ServiceEvent::Kind::Record, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), path});
    } catch (const std::exception& e) {
      logger_->error("cannot write the grasp record: {}", e.what());
    }
  }
  if (sequencer_->state() == sequencer::GraspState::Idle && last_state_ != sequencer::GraspState::Idle) {
    const std::string text = std::string(sequencer::toString(sequencer_->outcome())) +
                             (sequencer_->cause().empty() ? "" : ": " + sequencer_->cause());
    logger_->info("goal {} finished: {}", sequencer_->goalId(), text);
    publish({ServiceEvent::Kind::Finished, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), text});
  }
}

void GraspService::notifySystemd(std::int64_t now_ns) {
  if (!options_.notify_systemd) return;
  if (sequencer_->state() != last_state_) notifier_->status(std::string(sequencer::toString(sequencer_->state())) +
                                                            (sequencer_->goalId().empty() ? "" : " " + sequencer_->goalId()));
  const auto interval = notifier_->watchdogInterval();
  if (interval.count() == 0) return;
  // Ping only while the loop's heartbeat advances: a stuck loop lets systemd restart graspd.
  if (snapshot_.cycle != last_heartbeat_ && now_ns - last_watchdog_ns_ >= interval.count() * 1000 / 4) {
    notifier_->watchdog();
    last_watchdog_ns_ = now_ns;
    last_heartbeat_ = snapshot_.cycle;
  }
}

void GraspService::superviseOnce(std::int64_t now_ns) {
  logging::RtLogDrain(rt_log_, logger_).drain();
  if (supervisor_snapshots_.readFromNonRt(snapshot_)) last_snapshot_ns_ = now_ns;
  if (now_ns - last_snapshot_ns_ > kLoopSilentNs)
    logger_->error("the control loop published nothing for {} ms", (now_ns - last_snapshot_ns_) / 1'000'000);
  takeInbox(now_ns);
  finishReset(now_ns);
  worker::WorkerResult result;
  std::vector<worker::WorkerResult> results;
  while (worker_->pollResult(result)) {
    results.push_back(result);
    if (listener_ == nullptr) continue;
    if (result.plan) listener_->onPlan(sequencer_->goalId(), *result.plan);
    if (result.forces) listener_->onForces(sequencer_->goalId(), sequencer_->taskState(), *result.forces);
  }
  if (snapshot_.fault == control::LoopFault::None) {
    fault_description_.clear();
  } else if (fault_description_.empty()) {
    fault_description_ = faultDescription();
    refreshDeviceHealth(now_ns);  // the status shows the devices as they were at the fault
  }
  if (now_ns >= next_health_ns_) refreshDeviceHealth(now_ns);
  sequencer::SequencerInputs in{now_ns, &snapshot_, nullptr, nullptr, &fault_description_};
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

void GraspService::markGoalStart() {
  clock_->wakeLatency().mark(goal_wake_mark_);
  clock_->execution().mark(goal_execution_mark_);
  goal_overruns_mark_ = clock_->overruns();
  goal_missed_mark_ = clock_->missedDeadlines();
  goal_cycles_mark_ = clock_->cycles();
}

LoopSpanStats GraspService::goalLoopStats() const {
  LoopSpanStats g;
  g.wake_latency = clock_->wakeLatency().statsSince(goal_wake_mark_);
  g.execution = clock_->execution().statsSince(goal_execution_mark_);
  g.overruns = clock_->overruns() - goal_overruns_mark_;
  g.missed_deadlines = clock_->missedDeadlines() - goal_missed_mark_;
  g.cycles = clock_->cycles() - goal_cycles_mark_;
  return g;
}

// The devices' health, one line each, for the flight record's head.
std::vector<std::string> GraspService::deviceNotes() const {
  std::vector<std::string> notes;
  for (const DeviceHealth& h : devices_health_) {
    std::string note = "device " + h.device + ": " + toString(h.state) + ", last sample " +
                       std::to_string(static_cast<long long>(h.sample_age * 1e3)) + " ms ago, " +
                       std::to_string(h.reconnects) + " reconnects, worst gap " +
                       std::to_string(static_cast<long long>(h.worst_gap * 1e3)) + " ms";
    for (const auto& [kind, count] : h.decode_errors)
      if (count != 0) note += ", " + kind + " " + std::to_string(count);
    if (!h.fault.empty()) note += ", fault: " + h.fault;
    notes.push_back(note);
  }
  return notes;
}

// The grasp record's `loop` (since start), `loop_goal` and `devices` (docs/grasp-records.md).
void GraspService::addLoopAndDevices(config::Json& record) const {
  record["loop"] = config::Json{{"wake_latency", rt::toString(clock_->wakeLatency().stats())},
                                {"execution", rt::toString(clock_->execution().stats())},
                                {"overruns", clock_->overruns()}};
  const LoopSpanStats goal = goalLoopStats();
  record["loop_goal"] = config::Json{{"wake_latency", rt::toString(goal.wake_latency)},
                                     {"execution", rt::toString(goal.execution)},
                                     {"overruns", goal.overruns},
                                     {"missed_deadlines", goal.missed_deadlines},
                                     {"cycles", goal.cycles}};
  config::Json devices = config::Json::array();
  for (const DeviceHealth& h : devices_health_) {
    config::Json errors = config::Json::object();
    for (const auto& [kind, count] : h.decode_errors) errors[kind] = count;
    devices.push_back({{"device", h.device}, {"state", toString(h.state)}, {"sample_age_s", h.sample_age},
                       {"reconnects", h.reconnects}, {"worst_gap_s", h.worst_gap}, {"fault", h.fault},
                       {"decode_errors", errors}});
  }
  record["devices"] = devices;
}

void GraspService::refreshDeviceHealth(std::int64_t now_ns) {
  next_health_ns_ = now_ns + kHealthPeriodNs;
  const std::int64_t read_ns = rt::monotonicNowNs();  // the samples' ages as of now, never negative
  const auto all = devices_->diagnostics();
  const drivers::CycleStatus statuses[3] = {snapshot_.hand_status, snapshot_.arm_status, snapshot_.tactile_status};
  for (std::size_t k = 0; k < all.size() && k < devices_health_.size(); ++k) {
    const drivers::DriverDiagnostics& d = all[k].second;
    DeviceHealth& h = devices_health_[k];
    h.device = all[k].first;
    h.state = stateOf(d, statuses[k]);
    h.sample_age = d.last_sample_ns == 0 ? -1.0 : static_cast<double>(std::max<std::int64_t>(0, read_ns - d.last_sample_ns)) * 1e-9;
    h.reconnects = d.reconnects;
    h.worst_gap = static_cast<double>(d.worst_gap_ns) * 1e-9;
    h.fault = d.fault;
    h.endpoint = d.endpoint;
    h.decode_errors = d.decode_errors;
  }
}

// The loop's fault in words, with the driver's own text for a link fault (its fault code, the
// CAN error class, the bridge's status; for a silent link how long it listened in vain).
std::string GraspService::faultDescription() const {
  std::string text = control::describeFault(snapshot_.fault, snapshot_.fault_detail, joint_names_);
  const control::FaultDetail& d = snapshot_.fault_detail;
  if (!d.has_device || (d.field != control::FaultField::LinkStatus && d.field != control::FaultField::HandWrite)) return text;
  for (const auto& [name, diagnostics] : devices_->diagnostics()) {
    if (name != drivers::toString(d.device)) continue;
    if (!diagnostics.fault.empty()) text += "; the driver says: " + diagnostics.fault;
    if (!diagnostics.connected) text += "; not connected to " + diagnostics.endpoint;
    char silent[96];
    std::snprintf(silent, sizeof silent, "; listened %.1f ms without a sample, %llu reconnects",
                  static_cast<double>(diagnostics.silent_ns) * 1e-6, static_cast<unsigned long long>(diagnostics.reconnects));
    if (d.status == drivers::CycleStatus::Stale) text += silent;
  }
  return text;
}

void GraspService::run() {
  last_snapshot_ns_ = rt::monotonicNowNs();
  std::int64_t next = rt::monotonicNowNs();
  while (!stop_requested_.load()) {
    superviseOnce(rt::monotonicNowNs());
    next += kSupervisorPeriodNs;
    const std::int64_t wait = next - rt::monotonicNowNs();
    if (wait > 0) sleepNs(wait);
    else next = rt::monotonicNowNs();
  }
  safeShutdown();
}

void GraspService::safeShutdown() {
  if (options_.notify_systemd) notifier_->stopping();
  logger_->info("stopping: hand held where it is, arm stopped, drivers closed");
  control::LoopCommand hold;
  hold.generation = ~std::uint64_t{0};
  hold.mode = control::HandMode::Hold;
  command_buffer_.writeFromNonRt(hold);
  (void)devices_->arm().stop();
  // Let the loop take the hold and the arm driver send the stop before the threads end.
  const std::int64_t until = rt::monotonicNowNs() + 50'000'000;
  while (rt::monotonicNowNs() < until) {
    (void)supervisor_snapshots_.readFromNonRt(snapshot_);
    if (snapshot_.command_generation == hold.generation) break;
    sleepNs(1'000'000);
  }
  sleepNs(20'000'000);
  stopThreads();
  logging::RtLogDrain(rt_log_, logger_).drain();
  devices_->shutdown();
}

}  // namespace graspd::service
