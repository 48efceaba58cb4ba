// GraspService: the graspd process without its main(): the threads of design.md wired together.
//
//   control loop  ControlLoop on an rt::PeriodicLoop (SCHED_FIFO, pinned, locked memory, as the
//                 config asks; with warnings where privileges are missing)
//   worker        GraspWorker: the planner for new goals, the force LP while holding
//   driver I/O    inside the driver plugins (DeviceSet)
//   supervisor    run(): the GraspSequencer stepped every 5 ms on the newest loop snapshot, and
//                 at once when a worker answer, an intake answer or a command wakes it
//                 (rt::WakeupSignal; the loop never wakes it), its
//                 actions carried out (loop commands, arm commands, worker jobs), the RT log
//                 drained, sd_notify READY/STATUS/WATCHDOG, stop and reload requests applied
//                 between steps; nothing in a step blocks or grows with what a client sends
//   goal intake   GoalIntakeThread: goals parsed and bounded before the supervisor sees them
//   records       RecordWriter: flight and grasp records and the state file, off the supervisor
//
// Its outside interface is internal — submitGoal / command in, GraspListener events, plans and
// forces, status() and readLoopSnapshot() out — so adapters (the --goal option, the DDS adapter
// of daemon/dds) and tests drive it the same way, without sockets of their own. Data crosses threads only through rt/ buffers and queues.
// Lifecycle calls (construction, start, run's end) may block and throw with messages naming
// the setting or driver.
//
// Shutdown (requestStop, SIGTERM): with an object in the hand graspd first puts it down where
// it was taken (ABORT's path) within timeouts.shutdown, then holds, stops the arm and exits;
// in FAULT or HELD it holds and says so. The state file (grasp_state_file.hpp) always says
// whether an object may be in the hand, so a restart starts in HELD when it may.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <spdlog/fwd.h>  // spdlog::logger (declared only)

#include "config/daemon_config.hpp"
#include "logging/log_rate_limit.hpp"
#include "control/control_loop.hpp"
#include "rt/periodic_loop.hpp"
#include "rt/rt_log_queue.hpp"
#include "rt/spsc_queue.hpp"
#include "rt/thread_setup.hpp"
#include "rt/wakeup_signal.hpp"
#include "sequencer/grasp_sequencer.hpp"
#include "service/device_set.hpp"
#include "service/goal_intake.hpp"
#include "service/goal_intake_thread.hpp"
#include "service/record_writer.hpp"
#include "worker/grasp_worker.hpp"

namespace graspd::records {
class RecordDirectory;
}

namespace graspd::service {

class SystemdNotifier;

enum class CommandKind : std::uint8_t { Abort, Release, Reset, ConfirmEmpty };
const char* toString(CommandKind kind) noexcept;  // "abort", "release", "reset", "confirm_empty"

struct ServiceEvent {
  // Ended: a goal ended, into IDLE or FAULT (state), its grasp record queued; text its cause.
  // Finished: graspd is IDLE again after a goal (also after a fault's reset).
  // Record / Fault: a grasp record / flight record written (text the path).
  // Reload: a SIGHUP's configuration applied (text empty) or refused (text says why).
  enum class Kind { Transition, GoalAccepted, GoalRejected, CommandRejected, Ended, Finished, Fault, Record, Warning, Reload };
  ServiceEvent() = default;
  ServiceEvent(Kind k, std::string goal, sequencer::GraspState s, sequencer::Outcome o, std::string what,
               std::string refused_field = {})
      : kind(k), goal_id(std::move(goal)), state(s), outcome(o), text(std::move(what)), field(std::move(refused_field)) {}
  Kind kind = Kind::Transition;
  std::string goal_id;  // a refusal: the id as sent (empty when it came without)
  sequencer::GraspState state = sequencer::GraspState::Idle;
  sequencer::Outcome outcome = sequencer::Outcome::None;
  std::string text;   // the transition, the reason, the record's path
  std::string field;  // a refusal: the field refused ("" when graspd's state refused it)
  CommandKind command = CommandKind::Abort;  // CommandRejected: which command
};

// Supervisor thread; must not block (an adapter queues what it publishes).
class GraspListener {
 public:
  virtual ~GraspListener() = default;
  virtual void onEvent(const ServiceEvent& event) = 0;
  // Every plan the worker finishes for the goal that still waits for it (feasible or not),
  // under that goal's id; a plan of an aborted or superseded goal is never passed on.
  virtual void onPlan(const std::string& goal_id, const worker::PlanAnswer& plan) {
    (void)goal_id;
    (void)plan;
  }
  // Every force problem the worker solves while a grasp is held; task_state 0 is the hold.
  virtual void onForces(const std::string& goal_id, int task_state, const worker::ForceAnswer& forces) {
    (void)goal_id;
    (void)task_state;
    (void)forces;
  }
};

// One device's health, as graspd sees it (GraspStatus's per-device block, docs/dds.md).
enum class DeviceState : std::uint8_t { Ok, Stale, Fault, Disconnected };
const char* toString(DeviceState state) noexcept;

struct DeviceHealth {
  std::string device;                  // hand, arm, tactile
  DeviceState state = DeviceState::Disconnected;
  double sample_age = -1.0;            // s since the last good sample, −1: none yet
  std::uint64_t reconnects = 0;
  double worst_gap = 0.0;              // s, the longest time between two good samples
  std::string fault;                   // the driver's own text of its latched fault
  std::string endpoint;
  std::vector<std::pair<std::string, std::uint64_t>> decode_errors;  // by kind
};

// The loop's timing over some span (since start, or the current goal's).
struct LoopSpanStats {
  rt::TimingStats wake_latency, execution;  // ns
  std::uint64_t overruns = 0, missed_deadlines = 0, cycles = 0;
};

struct ServiceStatus {
  sequencer::GraspState state = sequencer::GraspState::Idle;
  sequencer::Outcome outcome = sequencer::Outcome::None;
  std::string goal_id, cause;
  int task_state = 0;
  control::LoopSnapshot loop{};
  rt::TimingStats wake_latency, execution;  // ns
  std::uint64_t overruns = 0, missed_deadlines = 0, cycles = 0;
  std::string realtime;  // the real-time set-up's summary
  bool ready = false;
  std::array<DeviceHealth, 3> devices;  // hand, arm, tactile
  LoopSpanStats goal_loop;              // since the current (or last) goal was accepted
};

struct ServiceOptions {
  bool notify_systemd = true;
  double startup_timeout = 10.0;  // s for every driver to deliver data after activation
};

class GraspService {
 public:
  // Builds everything and loads and configures the drivers; touches no hardware. Throws.
  GraspService(config::DaemonConfig config, ServiceOptions options, std::shared_ptr<spdlog::logger> logger);
  ~GraspService();
  GraspService(const GraspService&) = delete;
  GraspService& operator=(const GraspService&) = delete;

  // Activates the drivers, starts the worker and the loop, and waits until every driver has
  // delivered data and the loop has ticked; then READY=1. Throws with the cause otherwise
  // (everything started is stopped again).
  void start();
  // The supervisor loop, on the calling thread, until requestStop(); then the safe shutdown:
  // hand held, arm stopped, loop and worker stopped, drivers closed.
  void run();
  void requestStop() noexcept { stop_requested_.store(true); }
  // SIGHUP (the main thread): re-reads and validates the configuration here (returns why not),
  // then hands it to the supervisor, which applies it between two steps in IDLE only and
  // reports the outcome as a Reload event (refused, with the state, otherwise).
  std::string requestReload();

  // Adapter side (ONE thread). False when the goal intake's or the command inbox's queue is
  // full (the adapter refuses at once).
  [[nodiscard]] bool submitGoal(GoalRequest goal);
  [[nodiscard]] bool command(CommandKind kind);
  void setListener(GraspListener* listener) { listener_ = listener; }  // before start()

  ServiceStatus status() const;
  // The loop's newest snapshot, for ONE status publisher thread (true when newer than the last).
  bool readLoopSnapshot(control::LoopSnapshot& out) noexcept { return status_snapshots_.readFromNonRt(out); }
  const rt::PeriodicLoop* loopClock() const { return clock_.get(); }
  const std::string& recordDirectory() const;
  // The supervisor's own step time (ns), for the benchmark of a supervisor under hostile goals.
  const rt::TimingHistogram& supervisorStepTimes() const { return step_times_; }

 private:
  void loopThread();
  void superviseOnce(std::int64_t now_ns);
  void takeCommands(std::int64_t now_ns);
  void takeGoals(std::int64_t now_ns);
  void takeReload();
  void takeWorkerResults(std::vector<worker::WorkerResult>& results);
  void takeWrittenRecords();
  void watchLoop(std::int64_t now_ns);
  void afterStep(std::int64_t now_ns);
  void publishStatus();
  void checkHeldAtStart(std::int64_t now_ns);
  std::string busyReason() const;
  void apply(const sequencer::SequencerActions& actions);
  void armRequest(const sequencer::ArmRequest& request);
  void recoverDrivers();
  void finishReset(std::int64_t now_ns);
  void publish(const ServiceEvent& event);
  void publishCommandRefusal(CommandKind kind, const std::string& reason);
  void notifySystemd(std::int64_t now_ns);
  void refreshDeviceHealth(std::int64_t now_ns);
  std::string faultDescription() const;
  std::vector<std::string> deviceNotes() const;
  void addLoopAndDevices(config::Json& record) const;
  void markGoalStart();
  LoopSpanStats goalLoopStats() const;
  void safeShutdown();
  void stopThreads();
  GraspStateRecord stateRecord() const;

  config::DaemonConfig config_;
  ServiceOptions options_;
  std::shared_ptr<spdlog::logger> logger_;
  std::unique_ptr<DeviceSet> devices_;
  rt::ToRtBuffer<control::LoopCommand> command_buffer_;
  rt::ToRtBuffer<control::ForceSetpoint> force_buffer_;
  rt::FromRtBuffer<control::LoopSnapshot> supervisor_snapshots_;
  rt::FromRtBuffer<control::LoopSnapshot> worker_snapshots_;
  rt::FromRtBuffer<control::LoopSnapshot> status_snapshots_;
  rt::RtLogQueue rt_log_;
  rt::WakeupSignal wakeup_;  // worker and intake answers, commands: a step at once
  std::unique_ptr<control::FlightRecorder> recorder_;
  std::unique_ptr<control::ControlLoop> loop_;
  std::unique_ptr<rt::PeriodicLoop> clock_;
  std::unique_ptr<worker::GraspWorker> worker_;
  std::unique_ptr<sequencer::GraspSequencer> sequencer_;
  std::unique_ptr<records::RecordDirectory> records_;
  std::unique_ptr<SystemdNotifier> notifier_;
  std::unique_ptr<GoalIntakeThread> intake_;
  std::unique_ptr<RecordWriter> writer_;
  rt::SpscQueue<CommandKind, 16> commands_;
  GraspListener* listener_ = nullptr;
  std::mutex reload_mutex_;  // the reload mailbox: main thread → supervisor
  std::shared_ptr<const config::DaemonConfig> pending_reload_;
  std::atomic<bool> reload_waiting_{false};
  std::atomic<bool> stopping_{false};  // goals are refused from the stop request on

  std::thread loop_thread_;
  std::atomic<bool> loop_running_{false};
  std::atomic<bool> loop_started_{false};
  std::atomic<bool> stop_requested_{false};
  rt::RealtimeReport realtime_;
  std::string realtime_error_;

  control::LoopSnapshot snapshot_{};
  planner::CancelToken plan_cancel_;  // the plan the worker computes now (cancelled once stale)
  std::uint64_t plan_goal_ = 0;       // the sequencer's number of that plan's goal
  bool loop_stuck_ = false;           // reported once per stall
  std::string stuck_cause_;
  std::int64_t last_step_ns_ = 0;     // the supervisor's own tick, for the watchdog
  rt::TimingHistogram step_times_;
  logging::LogRateLimit refusal_log_;  // a burst of refused goals is a summary, not a line each
  std::string last_state_file_;       // its last content, to write on change only
  std::int64_t reset_deadline_ns_ = 0;  // a reset waits for the recovered devices until then
  sequencer::GraspState last_state_ = sequencer::GraspState::Idle;
  std::uint64_t last_heartbeat_ = 0;
  std::int64_t last_watchdog_ns_ = 0, last_snapshot_ns_ = 0;
  std::uint64_t notify_dropped_logged_ = 0;  // messages systemd did not take, as last logged
  std::int64_t next_notify_log_ns_ = 0;
  std::vector<std::string> joint_names_;  // "index.flexion_1", for fault texts
  std::string fault_description_;         // the latched loop fault in words, once per fault
  std::int64_t next_health_ns_ = 0;
  std::array<DeviceHealth, 3> devices_health_;
  rt::TimingMark goal_wake_mark_, goal_execution_mark_;
  std::uint64_t goal_overruns_mark_ = 0, goal_missed_mark_ = 0, goal_cycles_mark_ = 0;
  mutable std::mutex status_mutex_;  // status_ between the supervisor and readers (not the loop)
  ServiceStatus status_;
};

}  // namespace graspd::service
