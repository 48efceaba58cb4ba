// GraspSequencer: the grasp procedure as a plain state machine (seed §6.1 steps 1–7, §7.2.2):
//
//   IDLE → PLANNING → REACHING → CLOSING → CONTACT → FORCE → HOLDING → TASK → RELEASE → IDLE,
//   ABORT (back out, then IDLE with the outcome) and FAULT (hold, wait for a reset) from anywhere,
//   HELD (an object may be in the hand: goals refused until a release or confirm-empty),
//   CLOSING or CONTACT → PLANNING again when the closing found the object off its pose and the
//   goal has closings left (sequence.grasp_attempts): the object located from the contacts, the
//   hand re-opened and backed out while the goal is re-planned there (sequencer_regrasp.cpp).
//
// A held object is never let go in the air (docs/faults.md, "Reactions by state"): ABORT with an
// object in the hand puts it down the way RELEASE does, turned back from a task leg by leg on
// verified forces only; torque_limit with it lifted puts it down through ABORT with the hold's
// least forces; a reset after a fault that left it in the hand goes to HELD, not IDLE. Every
// counter (goal, force task, loop command) only grows, across reconfigure() too, so no setpoint
// of an earlier grasp is ever taken for a later one's.
//
// It owns no thread, socket or clock: step() takes the newest loop snapshot, any answer of the
// worker and the time, and returns what to do — a LoopCommand for the control loop, an arm
// request, a plan or force task for the worker, a flight-record dump, a grasp record. graspd's
// supervisor carries the actions out; tests drive it with fake answers and a fake clock. Every
// state that waits for the world has a time-out; every failure ends in an Outcome naming its
// cause (grasp_state.hpp, docs/faults.md).
//
// Frames and units: poses and the object in the world {W}; contacts, forces in {H}; SI; times
// CLOCK_MONOTONIC ns.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/daemon_config.hpp"
#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"
#include "control/loop_interface.hpp"
#include "sequencer/grasp_state.hpp"
#include "sequencer/lift_off.hpp"
#include "sequencer/object_pose_source.hpp"
#include "worker/grasp_worker.hpp"

namespace graspd::sequencer {

struct GraspGoal {
  std::string id;
  std::shared_ptr<const config::PlanRequest> request;
  std::shared_ptr<const config::PlannedGrasp> plan;  // supplied with the goal: no planning
  double mass = 0.1;                 // kg: the task's mass, or the object library's
  bool skip_task = false;
  std::optional<double> hold_time;   // s in HOLDING and each task state; default: config
  std::optional<double> contact_uncertainty;  // δp_max of the force LP, m; default: config
  // δc of the force LP, m; default: the task's (or, without a task, the config's).
  std::optional<double> center_of_mass_uncertainty;
  // Where the object is: as `request` declares it, where graspd last put it down, or where a
  // perception node saw it (`observed`); submit() moves the request, and a supplied plan with
  // it, there.
  ObjectPoseSource pose_source = ObjectPoseSource::Goal;
  std::optional<ObservedObject> observed;  // with ObjectPoseSource::Topic
};

// Why submit() did not take a goal: the IDL field at fault (empty when graspd's state refused
// it: a goal runs, a fault waits, an object may be in the hand), and the reason in words.
struct GoalRefusal {
  std::string field;
  std::string reason;
  bool empty() const { return reason.empty(); }
};

struct ArmRequest {
  enum class Kind { None, MoveTo, Trajectory, Stop, Hold } kind = Kind::None;
  drivers::WristPose pose;     // MoveTo; with Trajectory, its last point
  double speed = 0.0;          // m/s
  double angular_speed = 0.0;  // rad/s
  std::vector<drivers::TrajectoryPoint> trajectory;  // Trajectory: ≤ drivers::kMaxTrajectoryPoints
};

// Where a held object was taken and how the hand backs out of it after putting it down: what a
// release from HELD needs, kept in graspd's state file across restarts ({W}; rad).
struct HeldObject {
  std::string goal_id;
  bool poses_known = false;  // false: only the tactile contacts say an object is there
  Eigen::Isometry3d put_down = Eigen::Isometry3d::Identity();  // the wrist where the object rests
  Eigen::Isometry3d pregrasp = Eigen::Isometry3d::Identity();  // then back along the approach
  Eigen::Isometry3d above = Eigen::Isometry3d::Identity();
  Eigen::VectorXd opening;   // the hand's posture once the object rests (the pre-shape)
  std::string since;         // why graspd thinks so, in words
};

struct SequencerActions {
  std::optional<control::LoopCommand> loop;
  ArmRequest arm;
  std::shared_ptr<const config::PlanRequest> plan_request;  // start planning (goal id below)
  std::uint64_t plan_goal = 0;
  bool set_force_task = false;
  std::shared_ptr<const worker::ForceTask> force_task;      // null with set_force_task: stop
  bool dump_flight_recorder = false;
  std::optional<config::Json> record;                       // a finished grasp
  std::vector<std::string> events;                          // one line per transition
  std::vector<std::string> refusals;  // a command refused after it was taken ("reset refused: …")
};

struct SequencerInputs {
  std::int64_t now_ns = 0;
  const control::LoopSnapshot* loop = nullptr;    // the newest (null until the first)
  const worker::PlanAnswer* plan = nullptr;       // arrived since the last step
  const worker::ForceAnswer* forces = nullptr;
  // The loop's latched fault in words (control/fault_description.hpp with the driver's own text),
  // when the supervisor has it: the fault's cause. Null: the fault's name alone.
  const std::string* fault_description = nullptr;
  // A fault the supervisor itself sees (the loop publishes nothing): FAULT with this cause.
  const std::string* supervisor_fault = nullptr;
};

struct SequencerSettings {
  config::TimeoutConfig timeouts;
  config::SequenceConfig sequence;
  config::LimitsConfig limits;
  config::UncertaintyConfig uncertainty;
  double arrive_position = 0.002;  // m: the arm is at its target within this
  double arrive_angle = 0.02;      // rad
  // rad, 5°: the largest step between the points of a turn of a held object (commandArmTurn). A
  // step is a chord: the object leaves its arc by r(1 − cos(step/2)), 0.7 mm at r = 0.19 m.
  double turn_step = 0.0873;
  double contact_region_floor = 0.004;  // m: the smallest region radius around a planned contact
  LiftOffSettings lift_off;             // the fingers leave a set-down object along its normals
  // rad, 8° (≈ 12 mm at the DLR/HIT II's fingertip): the least a finger closes on past its planned
  // contact before it counts as missed, whatever its share of sequence.overshoot (grasp_motion.hpp,
  // closingTarget). A put-down is 2–2.5 mm off; the index, pre-shaped 3 mm off, had 2 mm.
  double min_finger_overshoot = 0.14;
};

// The sequencer's settings from graspd's configuration (time-outs, sequence, limits, defaults).
SequencerSettings sequencerSettings(const config::DaemonConfig& config);

class GraspSequencer {
 public:
  GraspSequencer(SequencerSettings settings, const config::HandConfig& hand);

  // Supervisor thread. Each returns "" (an empty refusal) when taken, otherwise why not (a goal
  // runs, a fault waits, an object may be in the hand, nothing to act on, no put-down known).
  GoalRefusal submit(GraspGoal goal, std::int64_t now_ns);
  std::string abort(std::int64_t now_ns);    // ABORT from any running state
  // HOLDING or TASK: release now (the task is cut short); HELD: put the object down where it
  // was taken, then open and back out.
  std::string release(std::int64_t now_ns);
  // FAULT → IDLE once the loop's fault can be cleared (→ HELD when the object is in the hand).
  std::string reset(std::int64_t now_ns);
  std::string confirmEmpty(std::int64_t now_ns);  // HELD → IDLE: the operator saw the hand empty
  // Start-up found an object that may be in the hand: HELD (from IDLE only).
  void enterHeld(HeldObject held, std::int64_t now_ns);
  // New settings (a reload), in IDLE only; every counter keeps growing.
  std::string reconfigure(SequencerSettings settings);
  // Shutdown: true when an object is in the hand and is being put down (ABORT) before graspd
  // may stop; false when there is nothing to put down (or FAULT/HELD, where it stays held).
  bool shutdown(std::int64_t now_ns);
  // The record of a goal cut short by shutdown (outcome aborted), or nullopt when none runs.
  std::optional<config::Json> shutdownRecord(std::int64_t now_ns);
  // The object in the hand, if any: from FORCE until the hand opens after a put-down, and in
  // HELD (and in FAULT when the fault left it there).
  std::optional<HeldObject> heldObject() const;
  // Where graspd last put an object down (ObjectPoseSource::LastPutDown), if it still stands: a
  // later goal that closed the hand on an object of its size forgets it.
  const std::optional<RestingObject>& lastPutDown() const { return last_put_down_; }

  SequencerActions step(const SequencerInputs& in);

  GraspState state() const { return state_; }
  Outcome outcome() const { return outcome_; }
  const std::string& cause() const { return cause_; }
  const std::string& goalId() const { return goal_.id; }
  int taskState() const { return task_index_; }
  const config::PlannedGrasp* plan() const { return plan_.get(); }
  const worker::ForceAnswer* forces() const { return forces_.get(); }

 private:
  // The sequencer's clock counts ns (SequencerInputs::now_ns); its settings are in s.
  static double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }
  void enter(GraspState next, std::int64_t now_ns, SequencerActions& out);
  void finish(Outcome outcome, const std::string& cause, std::int64_t now_ns, SequencerActions& out);
  void fail(Outcome outcome, const std::string& cause, std::int64_t now_ns, SequencerActions& out);
  void fault(const std::string& cause, std::int64_t now_ns, SequencerActions& out);
  bool timedOut(double limit, std::int64_t now_ns) const;
  void commandLoop(control::HandMode mode, const Eigen::VectorXd& target, double speed,
                   SequencerActions& out, bool watch_contacts = false);
  void commandArm(const Eigen::Isometry3d& pose, bool slow, SequencerActions& out);
  // A held object turned from `from` to `to` about its centre `centre` ({W}): a timed trajectory
  // along the arc (grasp_motion.hpp: turnTrajectory), so that the object stays where it is
  // instead of swinging along the chord the arm would take to a single pose.
  void commandArmTurn(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, const Eigen::Vector3d& centre,
                      SequencerActions& out);
  // Whether a held object is turned away from its grasp orientation (the task left it turned),
  // with the wrist as measured at this step.
  bool turnedFromGrasp() const;
  bool armAt(const Eigen::Isometry3d& pose, const control::LoopSnapshot& s) const;
  bool handAt(const Eigen::VectorXd& target, const control::LoopSnapshot& s) const;

  void onPlanning(const SequencerInputs& in, SequencerActions& out);
  // CLOSING (a finger missed) and CONTACT (a contact outside its region): with closings left,
  // the object located from the fingers that touch it, the goal moved there and re-planned (a
  // supplied plan moved rigidly), the hand re-opened; otherwise, or when the contacts do not
  // locate it, the grasp fails with `outcome` and says why it was not retried.
  void regraspOrFail(Outcome outcome, const std::string& cause, const control::LoopSnapshot& s, std::int64_t now_ns,
                     SequencerActions& out);
  // PLANNING after a failed closing: the hand re-opens to its pre-shape and the arm backs out to
  // the pre-grasp pose; the new plan starts once both that and the plan are there.
  void onRegraspBackOut(const SequencerInputs& in, SequencerActions& out);
  // PLANNING after a failed closing (re-opening, re-planning): the only PLANNING the arm has
  // reached the object before.
  bool regrasping() const { return state_ == GraspState::Planning && reached_grasp_; }
  void onReaching(const SequencerInputs& in, SequencerActions& out);
  void onClosing(const SequencerInputs& in, SequencerActions& out);
  void onContact(const SequencerInputs& in, SequencerActions& out);
  void onForce(const SequencerInputs& in, SequencerActions& out);
  void onHolding(const SequencerInputs& in, SequencerActions& out);
  void onTask(const SequencerInputs& in, SequencerActions& out);
  void onRelease(const SequencerInputs& in, SequencerActions& out);
  void onAbort(const SequencerInputs& in, SequencerActions& out);
  void onFault(const SequencerInputs& in, SequencerActions& out);
  // RELEASE, and ABORT with an object in the hand: turned back, put down where it was taken
  // (contact watching off), the hand opened, the arm back out; `what` names the state in a time-out.
  void putDownAndBackOut(const SequencerInputs& in, SequencerActions& out, const char* what);
  // Its phase 0 (sequencer_turn_back.cpp): a turned object back to the lifted pose through the
  // task states' poses it was turned through, in reverse, each leg on forces solved and verified
  // for it before the arm turns, as the task turned it forward. NoForces: a leg's forces were not
  // verified within timeouts_s.force (the object is then set down as it is turned).
  enum class TurnBack { Turning, Back, NoForces };
  TurnBack turnBack(const SequencerInputs& in, SequencerActions& out, const char* what);
  // The next leg: from the wrist to the newest pose of turned_through_ it is not at (the lifted
  // pose when none is left), its force task started.
  void startWayBackLeg(std::int64_t now_ns, SequencerActions& out);
  // A force answer for the way back's leg (or the torque relief's first answer), taken and told
  // (turnBack's caller takes it first, in every phase: the relief's answer may come after).
  void takeWayBackForces(const SequencerInputs& in, SequencerActions& out);
  // Its phase 2: forces kept, contact watching off, the arm down to putDownPose(as_turned).
  void beginPutDown(const control::LoopSnapshot& s, SequencerActions& out, bool as_turned);
  void onReleaseFromHeld(const SequencerInputs& in, SequencerActions& out);
  void finishReset(const SequencerInputs& in, SequencerActions& out);
  // torque_limit with the object in the hand: the hold's force problem (the least forces that
  // hold it as it is) and ABORT's put-down instead of opening in the air.
  void relieveTorque(const std::string& cause, std::int64_t now_ns, SequencerActions& out);
  void reactToFault(const SequencerInputs& in, SequencerActions& out);
  HeldObject heldHere() const;  // the grasp of this process as a HeldObject
  void startPlan(std::shared_ptr<const config::PlannedGrasp> plan, std::int64_t now_ns, SequencerActions& out);
  // The force task of the state (a task state: gravity where it turns to and on the way); with
  // `turning_to`, a way-back leg's from the wrist to there.
  void startForceTask(SequencerActions& out, const Eigen::Isometry3d* turning_to = nullptr);
  // The wrist pose that sets the object down where it rested (plus put_down_clearance), with the
  // object located in the hand again from the contacts of `s`: in the grasp's orientation, or
  // `as_turned` in the wrist's present one (its lowest point where that rested).
  // Also returns where the object then rests ({W}: across the table as located in the hand with
  // the wrist there, at the height it was taken from) and where it is in the hand.
  struct PutDown {
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d object_in_hand = Eigen::Isometry3d::Identity();  // {H}, as located there
  };
  PutDown putDownPose(const control::LoopSnapshot& s, SequencerActions& out, bool as_turned = false) const;
  // Its phase 3, the object resting: the force task stopped, the put-down kept, the springs
  // unloaded (then the lift-off, then the opening).
  void beginLetGo(const control::LoopSnapshot& s, SequencerActions& out);
  // The hand's joints with every contact lifted off the set-down object along its normal (lift_off.hpp).
  Eigen::VectorXd liftOff(const control::LoopSnapshot& s, SequencerActions& out) const;
  // The object rests on the table, the hand about to let go: where it rests is the last put-down.
  void rememberPutDown(SequencerActions& out);
  // submit(): the goal's request and plan moved to where the last put-down left the object.
  GoalRefusal placeAtLastPutDown(GraspGoal& goal) const;
  // submit(): the goal's request and plan moved to where a perception node saw the object;
  // `note` says where, for the goal's first event.
  GoalRefusal placeAtObserved(GraspGoal& goal, std::string& note) const;
  void nextTaskState(std::int64_t now_ns, SequencerActions& out);
  config::Json recordJson(std::int64_t now_ns) const;
  // HOLDING and TASK: takes the worker's newest answer; false when the grasp failed on it.
  bool takeResolve(const SequencerInputs& in, SequencerActions& out, const std::string& where);
  // The grasp record's entry for the forces that hold a task state (0: held, before the task).
  void recordForces(int task_state, const worker::ForceAnswer& answer);
  // CONTACT: the object's position in the hand from the measured contacts (object_position_fit.hpp).
  void locateObject(const std::vector<Eigen::Vector3d>& contacts, SequencerActions& out);

  SequencerSettings settings_;
  online::HandModel hand_;
  std::vector<std::string> joint_names_;
  GraspState state_ = GraspState::Idle;
  Outcome outcome_ = Outcome::None;
  std::string cause_;
  GraspGoal goal_;
  std::uint64_t plan_counter_ = 0;  // the plan waited for: one per goal and per re-plan
  std::shared_ptr<const config::PlannedGrasp> plan_;
  std::shared_ptr<const worker::ForceAnswer> forces_;
  std::shared_ptr<const worker::ForceTask> task_;
  std::uint64_t force_task_counter_ = 0;
  std::uint64_t first_force_task_ = 0;  // of this grasp: the loop ignores older setpoints
  bool reset_pending_ = false;
  bool pending_start_ = false;     // submitted: starts at the next step
  bool abort_requested_ = false;
  bool release_requested_ = false;
  bool shutdown_requested_ = false;  // the abort is graspd's shutdown
  std::uint64_t reset_generation_ = 0;
  Eigen::Isometry3d object_in_hand_ = Eigen::Isometry3d::Identity();
  std::uint64_t loop_generation_ = 0;
  std::int64_t entered_ns_ = 0;      // when the current state (or phase) began
  std::int64_t goal_start_ns_ = 0;
  int phase_ = 0;
  int task_index_ = 0;
  bool held_ = false;                 // the object is in the hand: from FORCE until the hand opens
  bool put_down_on_abort_ = false;    // ABORT puts the held object down first
  bool releasing_held_ = false;       // RELEASE from HELD (held_object_'s poses)
  std::uint64_t relief_generation_ = 0;  // the torque relief's loop command (its clear_fault)
  std::uint64_t relief_task_ = 0;         // the relief's force task, until its first answer is told
  // {W}: the wrist poses a task turned the object through, the lifted pose first; a put-down's
  // way back turns it back through them, newest first, and drops each it reaches.
  std::vector<Eigen::Isometry3d> turned_through_;
  // The way back's leg under way: its force task (0: none; each state starts without), its
  // first answer, whether that was verified, whether the arm turns, and where to.
  std::uint64_t way_back_task_ = 0;
  std::int64_t way_back_since_ns_ = 0;
  bool way_back_answered_ = false;
  bool way_back_verified_ = false;
  bool way_back_turning_ = false;
  Eigen::Isometry3d way_back_to_ = Eigen::Isometry3d::Identity();
  int way_back_to_state_ = 0;  // the task state whose pose that is (0: the lifted pose)
  std::optional<HeldObject> held_object_;  // HELD: what may be in the hand
  bool reached_grasp_ = false;        // the arm reached the grasp pose
  int attempt_ = 1;                   // the closing this goal is at (1 … sequence.grasp_attempts)
  std::shared_ptr<const config::PlannedGrasp> replanned_;  // its plan, once there
  config::Json record_attempts_ = config::Json::array();    // the closings that failed and were retried
  Eigen::Isometry3d pregrasp_, grasp_, lifted_, task_pose_, turn_pose_, above_;
  Eigen::Isometry3d task_from_ = Eigen::Isometry3d::Identity();  // the wrist pose a task state turns from
  Eigen::Isometry3d put_down_ = Eigen::Isometry3d::Identity();   // where RELEASE lowers the wrist to
  Eigen::Isometry3d put_down_object_ = Eigen::Isometry3d::Identity();  // {W}: where the object then rests
  Eigen::Isometry3d put_down_in_hand_ = Eigen::Isometry3d::Identity();  // {H}: the object located at the put-down
  Eigen::VectorXd unloaded_;  // rad: every motor at its link, the springs unloaded, once it rests
  Eigen::VectorXd lift_off_;  // rad: then the fingers lifted off it before the hand opens
  std::optional<RestingObject> last_put_down_;  // the newest object set down and let go
  std::string start_note_;  // submit() → the goal's first step: said as it starts (where its object is)
  Eigen::Isometry3d back_out_ = Eigen::Isometry3d::Identity();   // where the open hand then retreats to
  Eigen::Vector3d rest_centre_ = Eigen::Vector3d::Zero();         // {W}: the object located at CONTACT
  Eigen::VectorXd open_, preshape_, closing_target_;
  Eigen::VectorXd put_down_opening_;  // the hand's opening once the object rests: preshape_, then open_ when set down turned
  bool open_fully_after_ = false;     // set down turned: open_ follows preshape_ before the hand backs out
  std::string approach_;  // which approach line the plan's grasp is reached along
  Eigen::Isometry3d start_wrist_ = Eigen::Isometry3d::Identity();  // where the arm was at PLANNING
  Eigen::Vector3d lifted_centre_ = Eigen::Vector3d::Zero();
  Eigen::Isometry3d wrist_ = Eigen::Isometry3d::Identity();  // the arm's measured pose at this step
  double contact_uncertainty_ = 0.0;
  std::int64_t settled_since_ = 0;
  // A re-solve of the held grasp that fails leaves the last verified forces in the loop; the
  // grasp fails when none succeeds within timeouts.force of the first failure.
  std::int64_t unverified_since_ = 0;  // 0: the applied forces are verified for the newest contacts
  int failed_resolves_ = 0;
  std::string last_resolve_failure_;
  std::shared_ptr<const worker::ForceAnswer> last_failed_answer_;  // the newest unapplied answer
  std::vector<std::pair<std::string, double>> state_times_;  // state, seconds since the goal began
  config::Json record_contacts_ = config::Json::array();
  config::Json record_forces_ = config::Json::array();
  config::Json record_object_fit_;
  config::Json record_put_down_;  // where the object was set down ({W} pose), when it was
  config::Json record_way_back_ = config::Json::array();  // each leg of a put-down's way back
};

}  // namespace graspd::sequencer
