// The sequencer's ending states, where an object in the hand is put down and never let go in
// the air: RELEASE (and ABORT with the object in the hand) putting it down where it was taken,
// ABORT backing out with an empty hand, the torque relief, FAULT's reset (to HELD when the
// object stayed in the hand) and HELD's release. See grasp_sequencer.hpp and docs/faults.md,
// "Reactions by state".
#include <cstdio>

#include "planner_online/degrees.hpp"
#include "sequencer/grasp_motion.hpp"
#include "sequencer/grasp_sequencer.hpp"

namespace graspd::sequencer {

void GraspSequencer::putDownAndBackOut(const SequencerInputs& in, SequencerActions& out, const char* what) {
  const control::LoopSnapshot& s = *in.loop;
  takeWayBackForces(in, out);
  if (phase_ == 0) {
    // A task left the object turned: back to the lifted pose first, leg by leg on verified
    // forces (sequencer_turn_back.cpp); a leg without them sets the object down as it is turned.
    const TurnBack back = turnBack(in, out, what);
    if (back == TurnBack::NoForces) return beginPutDown(s, out, true);
    if (back == TurnBack::Back) beginPutDown(s, out, false);
  } else if (phase_ == 2 && armAt(put_down_, s)) {
    beginLetGo(s, out);
  } else if (phase_ == 3 && handAt(unloaded_, s)) {
    phase_ = 4;
    commandLoop(control::HandMode::MoveTo, lift_off_, settings_.limits.opening_speed, out);
    out.loop->synchronized = true;
  } else if (phase_ == 4 && handAt(lift_off_, s)) {
    phase_ = 5;
    commandLoop(control::HandMode::MoveTo, put_down_opening_, settings_.limits.opening_speed, out);
  } else if (phase_ == 5 && handAt(put_down_opening_, s) && open_fully_after_) {
    open_fully_after_ = false;
    put_down_opening_ = open_;
    commandLoop(control::HandMode::MoveTo, open_, settings_.limits.opening_speed, out);
  } else if (phase_ == 5 && handAt(put_down_opening_, s)) {
    phase_ = 6;
    commandArm(back_out_, true, out);
  } else if (phase_ == 6 && armAt(back_out_, s)) {
    phase_ = 7;
    commandArm(above_, false, out);
  } else if (phase_ == 7 && armAt(above_, s)) {
    return finish(outcome_ == Outcome::None ? Outcome::Succeeded : outcome_, cause_, in.now_ns, out);
  }
  if (timedOut(settings_.timeouts.release, in.now_ns)) fault(std::string(what) + " did not complete in time", in.now_ns, out);
}

void GraspSequencer::beginPutDown(const control::LoopSnapshot& s, SequencerActions& out, bool as_turned) {
  phase_ = 2;
  // Coming down, the table takes the object's weight back and a contact may lift off: the
  // forces stay, the loop stops judging lost contacts and slip.
  commandLoop(control::HandMode::Force, Eigen::VectorXd(), 0.0, out, false);
  const PutDown down = putDownPose(s, out, as_turned);
  put_down_ = down.wrist;
  put_down_object_ = down.object;
  put_down_in_hand_ = down.object_in_hand;
  // The open hand leaves the way it came, in the hand's own frame: turned, the same retreat.
  // Turned, it then opens fully before it backs out: the pre-shape's standoffs were planned for
  // the object where the grasp found it, and a task that ends in a torque fault has moved it in
  // the hand (in mock_world a finger touched the lying cylinder on the way out and set it
  // rolling). Not in one move from the grasp: that release pushed it rolling too.
  back_out_ = as_turned ? put_down_ * grasp_.inverse() * pregrasp_ : pregrasp_;
  put_down_opening_ = preshape_.size() ? preshape_ : open_;
  open_fully_after_ = as_turned && preshape_.size();
  commandArm(put_down_, true, out);
}

void GraspSequencer::beginLetGo(const control::LoopSnapshot& s, SequencerActions& out) {
  phase_ = 3;
  out.set_force_task = true;
  out.force_task = nullptr;
  task_.reset();
  held_ = false;  // it rests on the table: opening now lets go of nothing in the air
  rememberPutDown(out);
  // The fingers let go together: first every joint's spring unloads, its motor brought to the
  // link in one synchronized move, so that every contact force falls in proportion and none
  // pushes the object while the others have let go (a lying cylinder rolls away from the last
  // finger); then each contact leaves along its normal, before the hand opens. The lift-off is
  // worked out now, while the tactile contacts are still there.
  lift_off_ = liftOff(s, out);
  unloaded_.resize(hand_.jointCount());
  for (int j = 0; j < hand_.jointCount(); ++j) unloaded_[j] = s.joint_position[static_cast<std::size_t>(j)];
  commandLoop(control::HandMode::MoveTo, unloaded_, settings_.limits.opening_speed, out);
  out.loop->synchronized = true;
}

Eigen::VectorXd GraspSequencer::liftOff(const control::LoopSnapshot& s, SequencerActions& out) const {
  const planner::ObjectShape& shape = *goal_.request->object.model;
  Eigen::VectorXd joints(hand_.jointCount());
  for (int j = 0; j < hand_.jointCount(); ++j) joints[j] = s.joint_position[static_cast<std::size_t>(j)];
  std::vector<std::optional<FingerContact>> contacts(static_cast<std::size_t>(hand_.fingerCount()));
  for (int f = 0; f < hand_.fingerCount(); ++f) {
    const control::FingerState& finger = s.fingers[static_cast<std::size_t>(f)];
    if (!finger.point_valid) continue;
    const Eigen::Vector3d in_hand(finger.point[0], finger.point[1], finger.point[2]);
    const Eigen::Vector3d normal = put_down_in_hand_.linear() * shape.outwardNormal(put_down_in_hand_.inverse() * in_hand);
    contacts[static_cast<std::size_t>(f)] =
        FingerContact{Eigen::Vector3d(finger.point_in_tip[0], finger.point_in_tip[1], finger.point_in_tip[2]), normal};
  }
  const LiftOff lift = liftOffPosture(hand_, joints, contacts, settings_.lift_off);
  std::string text = "lifting the fingers off along the contact normals:";
  for (int f = 0; f < hand_.fingerCount(); ++f) {
    char finger[64];
    std::snprintf(finger, sizeof finger, "%s %s %.1f mm", f ? "," : "", hand_.finger_names[static_cast<std::size_t>(f)].c_str(),
                  lift.lifted[static_cast<std::size_t>(f)] * 1e3);
    text += finger;
  }
  out.events.push_back(text);
  return lift.posture;
}

void GraspSequencer::rememberPutDown(SequencerActions& out) {
  last_put_down_ = RestingObject{goal_.id, goal_.request->object.dimensions, put_down_object_};
  record_put_down_ = config::poseJson(put_down_object_);
  Eigen::Isometry3d taken = goal_.request->object.pose;  // as located at CONTACT
  taken.translation() = rest_centre_;
  const PoseError moved = poseError(put_down_object_, taken);
  char text[200];
  std::snprintf(text, sizeof text, "object set down at (%.4f, %.4f, %.4f) m: %.1f mm and %.1f° from the pose it was taken at",
                put_down_object_.translation().x(), put_down_object_.translation().y(), put_down_object_.translation().z(),
                moved.position * 1e3, moved.angle * online::kDegreesPerRadian);
  out.events.push_back(text);
}

void GraspSequencer::onRelease(const SequencerInputs& in, SequencerActions& out) {
  if (releasing_held_) return onReleaseFromHeld(in, out);
  putDownAndBackOut(in, out, "RELEASE");
}

void GraspSequencer::onAbort(const SequencerInputs& in, SequencerActions& out) {
  if (put_down_on_abort_) return putDownAndBackOut(in, out, "ABORT");
  // Nothing in the hand: stop the arm where it is, open, and back out the way the hand came.
  const control::LoopSnapshot& s = *in.loop;
  const Eigen::VectorXd& opening = preshape_.size() ? preshape_ : open_;
  if (phase_ == 0) {
    phase_ = 1;
    out.arm.kind = ArmRequest::Kind::Hold;
    if (task_) {
      out.set_force_task = true;
      out.force_task = nullptr;
      task_.reset();
    }
    commandLoop(control::HandMode::MoveTo, opening, settings_.limits.opening_speed, out);
  } else if (phase_ == 1 && handAt(opening, s)) {
    phase_ = 2;
    if (reached_grasp_) commandArm(pregrasp_, true, out);
  } else if (phase_ == 2 && (!reached_grasp_ || armAt(pregrasp_, s))) {
    phase_ = 3;
    if (reached_grasp_) commandArm(above_, false, out);
  } else if (phase_ == 3 && (!reached_grasp_ || armAt(above_, s))) {
    return finish(outcome_, cause_, in.now_ns, out);
  }
  if (timedOut(settings_.timeouts.release, in.now_ns)) fault("ABORT did not complete in time", in.now_ns, out);
}

void GraspSequencer::relieveTorque(const std::string& cause, std::int64_t now_ns, SequencerActions& out) {
  out.events.push_back("fault: " + cause + "; the object is in the hand: it is put down with the hold's least forces, not opened in the air");
  outcome_ = Outcome::Fault;
  cause_ = cause;
  out.dump_flight_recorder = true;
  put_down_on_abort_ = true;
  enter(GraspState::Abort, now_ns, out);
  // The hold's force problem for the object as it is, and, when a task left it turned, on the
  // first leg of its way back (to the task state's pose it last reached, or the lifted pose):
  // the least forces that hold it there, solved afresh. Until a verified answer comes the last
  // verified setpoint stays in force: the force LP bounds its torques at the posture it was
  // solved for, so the overload came from the link pushed off that posture (a load, the object
  // moving), not from the forces.
  // Holding the motors instead kept the index's motor where the clamp had dragged it open, and
  // once the load went the finger no longer gripped: the turned object slipped in the air.
  if (turnedFromGrasp()) startWayBackLeg(now_ns, out);  // its answer turns the first leg back
  else startForceTask(out);
  relief_task_ = task_->id;
  commandLoop(control::HandMode::Force, Eigen::VectorXd(), 0.0, out, false);
  out.loop->clear_fault = true;
  relief_generation_ = out.loop->generation;
}

void GraspSequencer::onFault(const SequencerInputs& in, SequencerActions& out) {
  if (reset_pending_) {
    reset_pending_ = false;
    control::LoopCommand c;
    c.generation = ++loop_generation_;
    c.mode = control::HandMode::Hold;
    c.clear_fault = true;
    c.sequencer_state = static_cast<std::uint8_t>(state_);
    out.loop = c;
    reset_generation_ = c.generation;
    entered_ns_ = in.now_ns;
    return;
  }
  if (reset_generation_ != 0 && in.loop->command_generation == reset_generation_) finishReset(in, out);
}

void GraspSequencer::finishReset(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  if (s.fault != control::LoopFault::None) {
    // The loop took the reset; a cause that persists latches again at once.
    out.refusals.push_back(std::string("reset refused: ") + std::string(control::toString(s.fault)) + " persists");
    cause_ = std::string(control::toString(s.fault));
    reset_generation_ = 0;
    return;
  }
  if (seconds(in.now_ns - entered_ns_) <= 0.05) return;
  reset_generation_ = 0;
  relief_generation_ = 0;
  if (held_object_) {
    // The object stayed in the hand: HELD, never IDLE, so that no goal's pre-shape opens it.
    if (held_ && goal_.request) held_object_->put_down = putDownPose(s, out).wrist;
    held_ = false;
    if (task_) {
      out.set_force_task = true;
      out.force_task = nullptr;
      task_.reset();
    }
    out.events.push_back("reset: the object is still in the hand (" + held_object_->since +
                         "): HELD until graspctl release puts it down or graspctl confirm-empty");
    enter(GraspState::Held, in.now_ns, out);
    return;
  }
  finish(Outcome::Fault, cause_, in.now_ns, out);
  out.record.reset();  // the fault's record was written when it happened
}

void GraspSequencer::onReleaseFromHeld(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  const HeldObject& h = *held_object_;
  if (phase_ == 0) {
    // No force task survives a fault or a restart: the motors hold where they are, and the
    // springs keep the object gripped while the arm takes it down.
    phase_ = 1;
    commandLoop(control::HandMode::Hold, Eigen::VectorXd(), 0.0, out);
    commandArm(h.put_down, true, out);
  } else if (phase_ == 1 && armAt(h.put_down, s)) {
    phase_ = 2;
    commandLoop(control::HandMode::MoveTo, h.opening, settings_.limits.opening_speed, out);
  } else if (phase_ == 2 && handAt(h.opening, s)) {
    phase_ = 3;
    commandArm(h.pregrasp, true, out);
  } else if (phase_ == 3 && armAt(h.pregrasp, s)) {
    phase_ = 4;
    commandArm(h.above, false, out);
  } else if (phase_ == 4 && armAt(h.above, s)) {
    releasing_held_ = false;
    held_object_.reset();
    return finish(Outcome::Aborted, "the held object was put down by a release from HELD", in.now_ns, out);
  }
  if (timedOut(settings_.timeouts.release, in.now_ns)) fault("RELEASE from HELD did not complete in time", in.now_ns, out);
}

}  // namespace graspd::sequencer
