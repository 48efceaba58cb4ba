// The grasp procedure as a state machine: transitions, time-outs and outcomes; see
// grasp_sequencer.hpp. The per-state handlers are in sequencer_states.cpp.
#include "sequencer/grasp_sequencer.hpp"

#include <cstdio>
#include <utility>

#include "sequencer/grasp_motion.hpp"
#include "sequencer/object_position_fit.hpp"

namespace graspd::sequencer {

SequencerSettings sequencerSettings(const config::DaemonConfig& c) {
  SequencerSettings s;
  s.timeouts = c.timeouts;
  s.sequence = c.sequence;
  s.limits = c.limits;
  s.uncertainty = c.uncertainty;
  return s;
}

GraspSequencer::GraspSequencer(SequencerSettings settings, const config::HandConfig& hand)
    : settings_(std::move(settings)), hand_(hand.model) {
  for (const config::JointConfig& j : hand.joints) joint_names_.push_back(j.name);
  open_ = settings_.sequence.open_posture;
  if (open_.size() != hand_.jointCount()) open_ = Eigen::VectorXd::Zero(hand_.jointCount());
}

GoalRefusal GraspSequencer::submit(GraspGoal goal, std::int64_t now_ns) {
  if (state_ == GraspState::Fault) return {"", "graspd is in FAULT (" + cause_ + "): send a reset first"};
  if (state_ == GraspState::Held)
    return {"", "an object may be in the hand (goal \"" + held_object_->goal_id + "\": " + held_object_->since +
                "): graspctl release puts it down where it was taken, graspctl confirm-empty once the hand is seen empty"};
  if (state_ != GraspState::Idle || pending_start_)
    return {"", "goal \"" + goal_.id + "\" is running (state " +
                    std::string(toString(pending_start_ ? GraspState::Planning : state_)) + ")"};
  if (!goal.request) return {"", "the goal has no request"};
  std::string note;
  if (goal.pose_source == ObjectPoseSource::LastPutDown)
    if (GoalRefusal refused = placeAtLastPutDown(goal); !refused.empty()) return refused;
  if (goal.pose_source == ObjectPoseSource::Topic)
    if (GoalRefusal refused = placeAtObserved(goal, note); !refused.empty()) return refused;
  goal_ = std::move(goal);
  start_note_ = std::move(note);
  ++plan_counter_;
  outcome_ = Outcome::None;
  cause_.clear();
  plan_.reset();
  forces_.reset();
  task_.reset();
  held_ = reached_grasp_ = put_down_on_abort_ = releasing_held_ = false;
  attempt_ = 1;
  replanned_.reset();
  record_attempts_ = config::Json::array();
  relief_generation_ = 0;
  relief_task_ = 0;
  turned_through_.clear();
  held_object_.reset();
  preshape_.resize(0);
  approach_.clear();
  task_index_ = 0;
  unverified_since_ = 0;
  failed_resolves_ = 0;
  last_resolve_failure_.clear();
  last_failed_answer_.reset();
  state_times_.clear();
  record_contacts_ = config::Json::array();
  record_forces_ = config::Json::array();
  record_object_fit_ = config::Json();
  record_put_down_ = config::Json();
  record_way_back_ = config::Json::array();
  goal_start_ns_ = now_ns;
  pending_start_ = true;
  return {};
}

std::string GraspSequencer::abort(std::int64_t now_ns) {
  (void)now_ns;
  if (state_ == GraspState::Abort) return "";  // already backing out
  if (state_ == GraspState::Release && !releasing_held_) return "";  // already putting it down
  if ((state_ == GraspState::Idle && !pending_start_) || state_ == GraspState::Fault || state_ == GraspState::Held)
    return "nothing to abort: graspd is in " + std::string(toString(state_));
  abort_requested_ = true;
  return "";
}

std::string GraspSequencer::release(std::int64_t now_ns) {
  (void)now_ns;
  if (state_ == GraspState::Held) {
    if (!held_object_->poses_known)
      return "release refused: graspd does not know where this object was taken (" + held_object_->since +
             "); put it down by hand, then graspctl confirm-empty";
    release_requested_ = true;
    return "";
  }
  if (state_ == GraspState::Holding || state_ == GraspState::Task) {
    release_requested_ = true;
    return "";
  }
  return "nothing to release: graspd is in " + std::string(toString(state_));
}

std::string GraspSequencer::reset(std::int64_t now_ns) {
  (void)now_ns;
  if (state_ != GraspState::Fault) return "nothing to reset: graspd is in " + std::string(toString(state_));
  reset_pending_ = true;
  return "";
}

std::string GraspSequencer::confirmEmpty(std::int64_t now_ns) {
  if (state_ != GraspState::Held) return "nothing to confirm: graspd is in " + std::string(toString(state_)) + ", not HELD";
  SequencerActions ignored;  // the transition is reported by the next step's state
  enter(GraspState::Idle, now_ns, ignored);
  held_object_.reset();
  held_ = false;
  outcome_ = Outcome::None;
  cause_ = "the operator confirmed the hand is empty";
  return "";
}

void GraspSequencer::enterHeld(HeldObject held, std::int64_t now_ns) {
  if (state_ != GraspState::Idle) return;
  goal_.id = held.goal_id;
  cause_ = "an object may be in the hand: " + held.since;
  held_object_ = std::move(held);
  state_ = GraspState::Held;
  entered_ns_ = now_ns;
}

std::string GraspSequencer::reconfigure(SequencerSettings settings) {
  if (pending_start_) return "reload refused: a goal is starting (PLANNING next); a reload applies in IDLE only";
  if (state_ != GraspState::Idle)
    return "reload refused: graspd is in " + std::string(toString(state_)) + "; a reload applies in IDLE only";
  settings_ = std::move(settings);
  open_ = settings_.sequence.open_posture;
  if (open_.size() != hand_.jointCount()) open_ = Eigen::VectorXd::Zero(hand_.jointCount());
  return "";
}

bool GraspSequencer::shutdown(std::int64_t now_ns) {
  (void)now_ns;
  if (state_ == GraspState::Fault || state_ == GraspState::Held || state_ == GraspState::Idle) return false;
  if (state_ == GraspState::Abort || (state_ == GraspState::Release && !releasing_held_)) return held_;
  if (!held_) return false;
  abort_requested_ = true;
  shutdown_requested_ = true;
  return true;
}

std::optional<config::Json> GraspSequencer::shutdownRecord(std::int64_t now_ns) {
  if ((state_ == GraspState::Idle && !pending_start_) || state_ == GraspState::Held) return std::nullopt;
  if (state_ != GraspState::Fault) {
    outcome_ = Outcome::Aborted;
    cause_ = "graspd stopped (SIGTERM) in " + std::string(toString(state_)) + (held_ ? " with the object held" : "");
  }
  return recordJson(now_ns);
}

HeldObject GraspSequencer::heldHere() const {
  HeldObject h;
  h.goal_id = goal_.id;
  h.poses_known = true;
  // Where it rested, plus the put-down clearance (RELEASE also corrects for a slip in the hand;
  // without the contacts of a later snapshot this is where the wrist took it).
  h.put_down = grasp_;
  h.put_down.translation().z() += settings_.sequence.put_down_clearance;
  h.pregrasp = pregrasp_;
  h.above = above_;
  h.opening = preshape_.size() ? preshape_ : open_;
  h.since = "held since " + std::string(toString(state_));
  return h;
}

std::optional<HeldObject> GraspSequencer::heldObject() const {
  if (state_ == GraspState::Held || (state_ == GraspState::Release && releasing_held_) ||
      (state_ == GraspState::Fault && held_object_))
    return held_object_;
  if (held_) return heldHere();
  return std::nullopt;
}

void GraspSequencer::enter(GraspState next, std::int64_t now_ns, SequencerActions& out) {
  char line[160];
  std::snprintf(line, sizeof line, "%s → %s", toString(state_).data(), toString(next).data());
  out.events.emplace_back(line);
  state_ = next;
  entered_ns_ = now_ns;
  phase_ = 0;
  way_back_task_ = 0;
  state_times_.emplace_back(std::string(toString(next)), static_cast<double>(now_ns - goal_start_ns_) * 1e-9);
}

void GraspSequencer::finish(Outcome outcome, const std::string& cause, std::int64_t now_ns, SequencerActions& out) {
  outcome_ = outcome;
  cause_ = cause;
  enter(GraspState::Idle, now_ns, out);
  out.record = recordJson(now_ns);
  if (out.set_force_task == false && task_) {
    out.set_force_task = true;
    out.force_task = nullptr;
  }
  task_.reset();
}

void GraspSequencer::fail(Outcome outcome, const std::string& cause, std::int64_t now_ns, SequencerActions& out) {
  out.events.push_back(std::string(toString(outcome)) + ": " + cause);
  replanned_.reset();
  // Before the arm first reached the object nothing is to be backed out of; a re-plan after a
  // failed closing is near it still.
  if ((state_ == GraspState::Planning && !regrasping()) || state_ == GraspState::Idle) {
    finish(outcome, cause, now_ns, out);
    return;
  }
  outcome_ = outcome;
  cause_ = cause;
  put_down_on_abort_ = held_;  // an object in the hand goes back down before the hand opens
  enter(GraspState::Abort, now_ns, out);
}

void GraspSequencer::reactToFault(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  std::string cause(control::toString(s.fault));
  if (s.fault_finger >= 0 && s.fault_finger < hand_.fingerCount() &&
      (s.fault == control::LoopFault::ContactLost || s.fault == control::LoopFault::Slip))
    cause += " (" + hand_.finger_names[static_cast<std::size_t>(s.fault_finger)] + ")";
  else if (in.fault_description != nullptr && !in.fault_description->empty())
    cause = *in.fault_description;
  if (relief_generation_ != 0 && s.fault == control::LoopFault::TorqueLimit) cause += " again, while putting the object down";
  fault(cause, in.now_ns, out);
}

void GraspSequencer::fault(const std::string& cause, std::int64_t now_ns, SequencerActions& out) {
  const bool torque = cause.rfind("torque_limit", 0) == 0;
  // With the object in the hand, too much torque is relieved by putting it down, not by opening.
  if (torque && held_ && relief_generation_ == 0 && state_ != GraspState::Held) return relieveTorque(cause, now_ns, out);
  // A goal submitted but not started ends here too: it is reported with the fault.
  const bool running = (state_ != GraspState::Idle && state_ != GraspState::Held) || pending_start_;
  pending_start_ = false;
  if (held_ && !held_object_) held_object_ = heldHere();
  if (held_object_) held_object_->since = "a fault (" + cause + ") in " + std::string(toString(state_));
  out.events.push_back("fault: " + cause);
  outcome_ = Outcome::Fault;
  cause_ = cause;
  enter(GraspState::Fault, now_ns, out);
  out.arm.kind = ArmRequest::Kind::Stop;
  out.dump_flight_recorder = true;
  if (torque && !held_ && !held_object_) {
    // Too much torque with nothing in the hand: relieve it by opening slowly (docs/faults.md).
    commandLoop(control::HandMode::MoveTo, open_, settings_.limits.opening_speed, out);
  } else {
    // Whatever the loop was doing (forcing, opening, closing) stops: it holds where it is.
    commandLoop(control::HandMode::Hold, Eigen::VectorXd(), 0.0, out);
  }
  if (task_) {
    out.set_force_task = true;
    out.force_task = nullptr;
  }
  if (running) out.record = recordJson(now_ns);
}

bool GraspSequencer::timedOut(double limit, std::int64_t now_ns) const {
  return static_cast<double>(now_ns - entered_ns_) * 1e-9 > limit;
}

void GraspSequencer::commandLoop(control::HandMode mode, const Eigen::VectorXd& target, double speed,
                                 SequencerActions& out, bool watch_contacts) {
  control::LoopCommand c;
  c.generation = ++loop_generation_;
  c.mode = mode;
  for (int j = 0; j < target.size() && j < control::kMaxJoints; ++j) c.target[static_cast<std::size_t>(j)] = target[j];
  c.speed = speed;
  c.watch_contacts = watch_contacts;
  c.min_force_task = first_force_task_;
  c.sequencer_state = static_cast<std::uint8_t>(state_);
  out.loop = c;
}

void GraspSequencer::commandArm(const Eigen::Isometry3d& pose, bool slow, SequencerActions& out) {
  out.arm.kind = ArmRequest::Kind::MoveTo;
  out.arm.pose = toWristPose(pose);
  out.arm.speed = slow ? settings_.limits.approach_speed : settings_.limits.transfer_speed;
  out.arm.angular_speed = settings_.limits.approach_angular_speed;
}

void GraspSequencer::commandArmTurn(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to,
                                    const Eigen::Vector3d& centre, SequencerActions& out) {
  commandArm(to, true, out);
  out.arm.kind = ArmRequest::Kind::Trajectory;
  out.arm.trajectory = turnTrajectory(from, to, centre, settings_.turn_step, out.arm.angular_speed, out.arm.speed);
}

bool GraspSequencer::turnedFromGrasp() const {
  return held_ && poseError(wrist_, grasp_).angle > settings_.arrive_angle;
}

GraspSequencer::PutDown GraspSequencer::putDownPose(const control::LoopSnapshot& s, SequencerActions& out,
                                                    bool as_turned) const {
  std::vector<Eigen::Vector3d> points;
  for (int f = 0; f < hand_.fingerCount(); ++f) {
    const control::FingerState& finger = s.fingers[static_cast<std::size_t>(f)];
    if (finger.point_valid) points.emplace_back(finger.point[0], finger.point[1], finger.point[2]);
  }
  const planner::ObjectShape& shape = *goal_.request->object.model;
  const PositionFit fit = fitObjectPosition(shape, object_in_hand_, points);
  const Eigen::Isometry3d in_hand = fit.converged ? fit.object_in_hand : object_in_hand_;
  const char* located = fit.converged ? "located from the contacts" : "not located again: as at CONTACT";
  Eigen::Isometry3d pose = grasp_;
  double raised_centre = 0.0;  // m: set down turned, how much higher its centre rests
  char text[200];
  if (as_turned) {
    // The wrist keeps its orientation; the object's lowest point goes where it was at rest.
    pose.linear() = wrist_.linear();
    const Eigen::Matrix3d now = (wrist_ * in_hand).linear(), rest = (grasp_ * object_in_hand_).linear();
    const double raised = depthBelowCentre(shape, now) - depthBelowCentre(shape, rest);
    raised_centre = raised;
    const Eigen::Vector3d centre = rest_centre_ + Eigen::Vector3d(0.0, 0.0, raised);
    pose.translation() = centre - pose.linear() * in_hand.translation();
    std::snprintf(text, sizeof text, "putting down as it is turned: its centre %.1f mm %s than at rest (%s)",
                  std::abs(raised) * 1e3, raised >= 0.0 ? "higher" : "lower", located);
  } else {
    // How far below (> 0) or above where it rested the object would be with the wrist at the grasp pose.
    const double sank = rest_centre_.z() - (grasp_ * in_hand).translation().z();
    pose.translation().z() += sank;
    std::snprintf(text, sizeof text, "putting down: the object is %.1f mm %s in the hand than when grasped (%s)",
                  std::abs(sank) * 1e3, sank >= 0.0 ? "lower" : "higher", located);
  }
  pose.translation().z() += settings_.sequence.put_down_clearance;
  out.events.push_back(text);
  // Where it then rests: across the table where the contacts place it, at the height it was
  // taken from (the table has not moved; the contacts' own height error, ~1 mm, would otherwise
  // add up over goals that each start from the last put-down), or, set down turned, that height
  // changed by how much higher its centre now lies above its lowest point.
  Eigen::Isometry3d object = pose * in_hand;
  object.translation().z() = goal_.request->object.pose.translation().z() + (as_turned ? raised_centre : 0.0);
  return {pose, object, in_hand};
}

bool GraspSequencer::armAt(const Eigen::Isometry3d& pose, const control::LoopSnapshot& s) const {
  const PoseError e = poseError(fromWristPose(s.arm.pose), pose);
  return e.position <= settings_.arrive_position && e.angle <= settings_.arrive_angle &&
         s.arm.mode != drivers::ArmMode::Moving;
}

bool GraspSequencer::handAt(const Eigen::VectorXd& target, const control::LoopSnapshot& s) const {
  for (int j = 0; j < target.size(); ++j)
    if (std::abs(s.motor_command[static_cast<std::size_t>(j)] - target[j]) > 1e-3) return false;
  return true;
}

SequencerActions GraspSequencer::step(const SequencerInputs& in) {
  SequencerActions out;
  if (in.loop == nullptr) return out;
  const control::LoopSnapshot& s = *in.loop;
  wrist_ = fromWristPose(s.arm.pose);
  if (state_ != GraspState::Fault) {
    if (in.supervisor_fault != nullptr) {
      fault(*in.supervisor_fault, in.now_ns, out);
      return out;
    }
    // The torque relief's own fault stays latched until the loop takes the relief's command.
    const bool relief_pending = relief_generation_ != 0 && s.command_generation < relief_generation_;
    if (s.fault != control::LoopFault::None && !relief_pending) {
      reactToFault(in, out);
      return out;
    }
  }
  if (pending_start_) {
    pending_start_ = false;
    if (!start_note_.empty()) out.events.push_back(std::move(start_note_));
    start_note_.clear();
    start_wrist_ = fromWristPose(s.arm.pose);
    if (goal_.plan) {
      state_ = GraspState::Planning;
      startPlan(goal_.plan, in.now_ns, out);
    } else {
      enter(GraspState::Planning, in.now_ns, out);
      out.plan_request = goal_.request;
      out.plan_goal = plan_counter_;
    }
    return out;
  }
  if (abort_requested_) {
    abort_requested_ = false;
    if (releasing_held_) {  // a release from HELD stopped: held again where it is
      releasing_held_ = false;
      out.arm.kind = ArmRequest::Kind::Stop;
      commandLoop(control::HandMode::Hold, Eigen::VectorXd(), 0.0, out);
      enter(GraspState::Held, in.now_ns, out);
      return out;
    }
    const bool stopping = std::exchange(shutdown_requested_, false);
    fail(Outcome::Aborted, stopping ? "graspd is stopping (SIGTERM): the object is put down first" : "abort command",
         in.now_ns, out);
    return out;
  }
  if (release_requested_) {
    release_requested_ = false;
    if (state_ == GraspState::Held) {
      releasing_held_ = true;
      enter(GraspState::Release, in.now_ns, out);
    } else if (state_ == GraspState::Holding || state_ == GraspState::Task) {
      enter(GraspState::Release, in.now_ns, out);
    }
  }
  switch (state_) {
    case GraspState::Idle: break;
    case GraspState::Planning: onPlanning(in, out); break;
    case GraspState::Reaching: onReaching(in, out); break;
    case GraspState::Closing: onClosing(in, out); break;
    case GraspState::Contact: onContact(in, out); break;
    case GraspState::Force: onForce(in, out); break;
    case GraspState::Holding: onHolding(in, out); break;
    case GraspState::Task: onTask(in, out); break;
    case GraspState::Release: onRelease(in, out); break;
    case GraspState::Abort: onAbort(in, out); break;
    case GraspState::Fault: onFault(in, out); break;
    case GraspState::Held: break;  // waits for a release or confirm-empty
  }
  return out;
}

}  // namespace graspd::sequencer
