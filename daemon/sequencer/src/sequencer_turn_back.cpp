// The way back of a put-down (RELEASE, and ABORT with the object in the hand): a task left the
// object turned, and it goes back to the lifted pose through the task states' poses in reverse,
// one leg at a time, each on forces solved and verified for that leg before the arm turns. The
// task turned it forward the same way: one set of forces need not hold the whole arc (the seed
// task's 90° way back in one leg, with its apex at g / cos 45°, is infeasible where each 30° leg
// is not), and the last task state's forces were verified for its own leg only. See
// grasp_sequencer.hpp and docs/faults.md, "Reactions by state".
#include <algorithm>
#include <cstdio>

#include "sequencer/grasp_motion.hpp"
#include "sequencer/grasp_sequencer.hpp"

namespace graspd::sequencer {

GraspSequencer::TurnBack GraspSequencer::turnBack(const SequencerInputs& in, SequencerActions& out, const char* what) {
  const control::LoopSnapshot& s = *in.loop;
  if (way_back_task_ == 0) {  // between legs
    if (!turnedFromGrasp()) return TurnBack::Back;
    startWayBackLeg(in.now_ns, out);
    return TurnBack::Turning;
  }
  if (!way_back_answered_ && seconds(in.now_ns - way_back_since_ns_) <= settings_.timeouts.force) return TurnBack::Turning;
  if (!way_back_verified_) {
    // Turning moves the weight across the fingers, and the forces in force are not known to
    // hold it on this leg.
    out.events.push_back(std::string(what) + ": no verified forces to turn the object back with: it is set down as it is turned");
    return TurnBack::NoForces;
  }
  if (!way_back_turning_) {
    way_back_turning_ = true;
    commandArmTurn(wrist_, way_back_to_, lifted_centre_, out);
    return TurnBack::Turning;
  }
  if (!armAt(way_back_to_, s)) return TurnBack::Turning;
  if (!turned_through_.empty()) turned_through_.pop_back();
  way_back_task_ = 0;
  return turnedFromGrasp() ? TurnBack::Turning : TurnBack::Back;
}

void GraspSequencer::startWayBackLeg(std::int64_t now_ns, SequencerActions& out) {
  // A task state's pose is in the list once the arm reached it: turned part-way to the next
  // state, the arm goes back to the newest first; at a pose, that pose is dropped.
  while (!turned_through_.empty() && poseError(wrist_, turned_through_.back()).angle <= settings_.arrive_angle)
    turned_through_.pop_back();
  way_back_to_ = turned_through_.empty() ? lifted_ : turned_through_.back();
  way_back_to_state_ = std::max(0, static_cast<int>(turned_through_.size()) - 1);
  startForceTask(out, &way_back_to_);
  way_back_task_ = task_->id;
  way_back_since_ns_ = now_ns;
  way_back_answered_ = way_back_verified_ = way_back_turning_ = false;
}

void GraspSequencer::takeWayBackForces(const SequencerInputs& in, SequencerActions& out) {
  if (in.forces == nullptr) return;
  const std::uint64_t id = in.forces->task_id;
  const bool relief = relief_task_ != 0 && id == relief_task_;
  const bool leg = way_back_task_ != 0 && id == way_back_task_ && !way_back_answered_;
  if (!relief && !leg) return;
  if (relief) relief_task_ = 0;  // its first answer only
  if (leg) {
    way_back_answered_ = true;
    way_back_verified_ = in.forces->applied;
    config::Json entry{{"to_task_state", way_back_to_state_}, {"applied", in.forces->applied},
                       {"sum_normal_force_n", in.forces->sum_normal_force}};
    if (!in.forces->applied) entry["reason"] = in.forces->reason;
    record_way_back_.push_back(entry);
  }
  const char* what = relief ? "torque relief" : "the way back";
  char text[240];
  if (in.forces->applied)
    std::snprintf(text, sizeof text, "%s: the least forces that hold the object, %.1f N of normal force (the grasp's: %.1f N)", what,
                  in.forces->sum_normal_force, forces_ ? forces_->sum_normal_force : 0.0);
  else
    std::snprintf(text, sizeof text, "%s: not verified, the grasp's last verified forces hold: %.120s", what, in.forces->reason.c_str());
  out.events.push_back(text);
}

}  // namespace graspd::sequencer
