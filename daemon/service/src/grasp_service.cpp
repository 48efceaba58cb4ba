// The graspd process without its main(): construction, start-up, the supervisor's run and
// the shutdown; the step itself is in supervisor_step.cpp. See grasp_service.hpp.
#include "service/grasp_service.hpp"

#include <chrono>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "control/fault_description.hpp"
#include "logging/printable_text.hpp"
#include "logging/rt_log_drain.hpp"
#include "records/record_directory.hpp"
#include "rt/monotonic_clock.hpp"
#include "service/systemd_notifier.hpp"
#include "service_settings.hpp"

namespace graspd::service {

namespace {

constexpr std::int64_t kSupervisorPeriodNs = 5'000'000;  // the sequencer's 200 Hz tick
// After start-up, how long the tactile contacts are watched for an object already in the hand.
constexpr std::int64_t kHeldCheckNs = 200'000'000;
constexpr int kHeldCheckFingers = 2;  // contacts on this many fingers: something may be held

std::vector<std::string> stateNames() {
  std::vector<std::string> names;
  for (int s = 0; s <= static_cast<int>(sequencer::kLastGraspState); ++s)
    names.emplace_back(sequencer::toString(static_cast<sequencer::GraspState>(s)));
  return names;
}

void sleepNs(std::int64_t ns) { std::this_thread::sleep_for(std::chrono::nanoseconds(ns)); }

std::vector<std::string> jointNames(const config::HandConfig& hand) {
  std::vector<std::string> names;
  for (int f = 0; f < hand.model.fingerCount(); ++f)
    for (int k = 0; k < hand.model.fingers[f].actuated_count; ++k)
      names.push_back(hand.model.finger_names[static_cast<std::size_t>(f)] + "." + hand.joints[static_cast<std::size_t>(k)].name);
  return names;
}

}  // namespace

const char* toString(CommandKind kind) noexcept {
  switch (kind) {
    case CommandKind::Abort: return "abort";
    case CommandKind::Release: return "release";
    case CommandKind::Reset: return "reset";
    case CommandKind::ConfirmEmpty: return "confirm_empty";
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
      config_.hand.model, jointStiffness(config_.hand), config::jointTorqueLimits(config_.hand), *config_.hand.fingertip_cloud,
      loopSettings(config_), control::LoopDrivers{&devices_->hand(), &devices_->tactile(), &devices_->arm()}, channels);
  clock_ = std::make_unique<rt::PeriodicLoop>(static_cast<std::int64_t>(1e9 / config_.loop.rate_hz));
  worker_ = std::make_unique<worker::GraspWorker>(config_.hand.model, forceTorqueLimits(config_),
                                                  workerSettings(config_), force_buffer_, worker_snapshots_);
  sequencer_ = std::make_unique<sequencer::GraspSequencer>(sequencer::sequencerSettings(config_), config_.hand);
  records_ = std::make_unique<records::RecordDirectory>(config_.record_directory, config_.flight_records_kept);
  writer_ = std::make_unique<RecordWriter>(*records_, *recorder_, config_.state_directory, stateNames());
  intake_ = std::make_unique<GoalIntakeThread>(std::make_shared<const config::DaemonConfig>(config_),
                                               [this] { return busyReason(); }, [this] { wakeup_.notifyFromNonRt(); });
  worker_->setAnswerListener([this] { wakeup_.notifyFromNonRt(); });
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
  writer_->start();
  intake_->start();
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
  checkHeldAtStart(rt::monotonicNowNs());
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.ready = true;
    status_.realtime = realtime_.summary();
    status_.loop = snapshot_;
    status_.state = sequencer_->state();
    status_.goal_id = sequencer_->goalId();
    status_.cause = sequencer_->cause();
  }
  if (options_.notify_systemd) notifier_->ready(std::string(sequencer::toString(sequencer_->state())));
  logger_->info("graspd ready: drivers active, control loop ticking ({})", sequencer::toString(sequencer_->state()));
}

// An object may already be in the hand: the state file says graspd stopped with one (a crash,
// SIGKILL, a power cut, a shutdown that could not put it down), or the fingertips feel one.
// Then graspd starts in HELD, and no goal's pre-shape opens the hand.
void GraspService::checkHeldAtStart(std::int64_t now_ns) {
  std::optional<sequencer::HeldObject> held;
  if (const auto saved = readGraspState(config_.state_directory, config_.hand.model.jointCount()); saved && saved->held)
    held = saved->held;
  // The contact detectors debounce: give the tactile stream a moment before judging.
  const std::int64_t until = now_ns + kHeldCheckNs;
  int touching = 0;
  while (rt::monotonicNowNs() < until) {
    (void)supervisor_snapshots_.readFromNonRt(snapshot_);
    touching = 0;
    for (int f = 0; f < snapshot_.finger_count; ++f) touching += snapshot_.fingers[static_cast<std::size_t>(f)].contact ? 1 : 0;
    if (touching >= kHeldCheckFingers) break;
    sleepNs(5'000'000);
  }
  if (!held && touching >= kHeldCheckFingers) {
    held = sequencer::HeldObject{};
    held->since = "the fingertips of " + std::to_string(touching) + " fingers touch something at start-up";
  }
  if (!held) return;
  sequencer_->enterHeld(*held, now_ns);
  logger_->warn("start-up: an object may be in the hand ({}): HELD; graspctl release puts it down{}", held->since,
                held->poses_known ? " where it was taken" : " only by hand (its poses are not known), then graspctl confirm-empty");
}

void GraspService::stopThreads() {
  if (intake_) intake_->stop();
  plan_cancel_.cancel();  // a plan in progress stops within one evaluation
  if (loop_running_.exchange(false) && loop_thread_.joinable()) loop_thread_.join();
  if (loop_thread_.joinable()) loop_thread_.join();
  if (worker_) worker_->stop();
  if (writer_) writer_->stop();  // writes what is queued
}

bool GraspService::submitGoal(GoalRequest goal) { return intake_->submitFromAdapter(std::move(goal)); }

bool GraspService::command(CommandKind kind) {
  if (!commands_.tryPush(kind)) return false;
  wakeup_.notifyFromNonRt();
  return true;
}

// Why a goal would be refused now without a look at it ("" when it would be taken).
std::string GraspService::busyReason() const {
  if (stopping_.load()) return "graspd is stopping";
  std::lock_guard<std::mutex> lock(status_mutex_);
  switch (status_.state) {
    case sequencer::GraspState::Idle: return "";
    case sequencer::GraspState::Fault: return "graspd is in FAULT (" + status_.cause + "): send a reset first";
    case sequencer::GraspState::Held:
      return "an object may be in the hand (" + status_.cause + "): graspctl release puts it down, graspctl confirm-empty once the hand is seen empty";
    default:
      return "goal \"" + logging::printable(status_.goal_id) + "\" is running (state " +
             std::string(sequencer::toString(status_.state)) + ")";
  }
}

std::string GraspService::requestReload() {
  try {
    auto fresh = std::make_shared<const config::DaemonConfig>(config::loadDaemonConfig(config_.path));
    {
      std::lock_guard<std::mutex> lock(reload_mutex_);
      pending_reload_ = std::move(fresh);
    }
    reload_waiting_.store(true);
    return "";
  } catch (const std::exception& e) {
    return std::string("reload refused: ") + e.what();
  }
}

GraspStateRecord GraspService::stateRecord() const {
  return GraspStateRecord{std::string(sequencer::toString(sequencer_->state())), sequencer_->goalId(), sequencer_->heldObject()};
}

void GraspService::run() {
  last_snapshot_ns_ = last_step_ns_ = rt::monotonicNowNs();
  std::int64_t next = rt::monotonicNowNs();
  // A step every 5 ms on a fixed grid, and one more whenever a worker answer, a goal's intake
  // answer or a command wakes the supervisor in between (acted on at once, not at the tick).
  const auto tick = [&] {
    superviseOnce(rt::monotonicNowNs());
    next += kSupervisorPeriodNs;
    if (next <= rt::monotonicNowNs()) next = rt::monotonicNowNs();  // behind: skip, do not burst
    while (rt::monotonicNowNs() < next && wakeup_.waitUntilFromOwner(next)) superviseOnce(rt::monotonicNowNs());
  };
  while (!stop_requested_.load()) tick();
  stopping_.store(true);
  // An object in the hand goes down first (ABORT's path), within timeouts.shutdown.
  const std::int64_t now = rt::monotonicNowNs();
  if (sequencer_->shutdown(now)) {
    logger_->info("stopping: the object is in the hand; putting it down first (at most {} s)", config_.timeouts.shutdown);
    const std::int64_t until = now + static_cast<std::int64_t>(config_.timeouts.shutdown * 1e9);
    while (sequencer_->heldObject() && sequencer_->state() != sequencer::GraspState::Fault && rt::monotonicNowNs() < until) tick();
    // Let ABORT open and back out, within the same bound.
    while (sequencer_->state() != sequencer::GraspState::Idle && sequencer_->state() != sequencer::GraspState::Fault &&
           rt::monotonicNowNs() < until)
      tick();
  }
  safeShutdown();
}

void GraspService::safeShutdown() {
  if (options_.notify_systemd) notifier_->stopping();
  const std::optional<sequencer::HeldObject> held = sequencer_->heldObject();
  if (held) logger_->warn("stopping with the object still in the hand ({}): the hand holds it, the state file says so", held->since);
  else logger_->info("stopping: hand held where it is, arm stopped, drivers closed");
  // A goal cut short leaves its record too.
  if (std::optional<config::Json> record = sequencer_->shutdownRecord(rt::monotonicNowNs())) {
    addLoopAndDevices(*record);
    (void)writer_->graspFromSupervisor(sequencer_->goalId(), std::move(*record));
    // A goal in FAULT ended at its fault (and said so then).
    if (sequencer_->state() != sequencer::GraspState::Fault)
      publish({ServiceEvent::Kind::Ended, sequencer_->goalId(), sequencer_->state(), sequencer_->outcome(), sequencer_->cause()});
  }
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
  try {
    writer_->writeStateNow(stateRecord());
  } catch (const std::exception& e) {
    logger_->error("cannot write the state file: {}", e.what());
  }
  takeWrittenRecords();  // what the record thread wrote as it stopped
  logging::RtLogDrain(rt_log_, logger_).drain();
  devices_->shutdown();
}

ServiceStatus GraspService::status() const {
  std::lock_guard<std::mutex> lock(status_mutex_);
  return status_;
}

}  // namespace graspd::service
