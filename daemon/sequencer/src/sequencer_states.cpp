// The grasp sequencer's per-state handlers; see grasp_sequencer.hpp.
#include <cmath>
#include <cstdio>

#include "config/force_problem_document.hpp"
#include "planner_online/degrees.hpp"
#include "sequencer/approach_planner.hpp"
#include "sequencer/grasp_motion.hpp"
#include "sequencer/grasp_sequencer.hpp"
#include "sequencer/object_position_fit.hpp"

namespace graspd::sequencer {

namespace {

std::string millimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", m * 1e3);
  return text;
}

Eigen::Vector3d toVector(const control::Point3& p) { return {p[0], p[1], p[2]}; }

}  // namespace

void GraspSequencer::onPlanning(const SequencerInputs& in, SequencerActions& out) {
  if (in.plan != nullptr && in.plan->goal_id == plan_counter_) {
    const std::string replan = regrasping() ? "re-plan for closing " + std::to_string(attempt_) + ": " : "";
    if (!in.plan->error.empty()) return fail(Outcome::PlanRejected, replan + "the planner failed: " + in.plan->error, in.now_ns, out);
    if (!in.plan->plan.result.feasible)
      return fail(Outcome::PlanInfeasible, replan + in.plan->plan.result.failure, in.now_ns, out);
    auto plan = std::make_shared<config::PlannedGrasp>(in.plan->plan);
    if (!regrasping()) return startPlan(std::move(plan), in.now_ns, out);
    replanned_ = std::move(plan);
  }
  if (regrasping()) return onRegraspBackOut(in, out);
  if (timedOut(settings_.timeouts.planning, in.now_ns))
    fail(Outcome::Timeout, "PLANNING took longer than its time-out", in.now_ns, out);
}

void GraspSequencer::startPlan(std::shared_ptr<const config::PlannedGrasp> plan, std::int64_t now_ns,
                               SequencerActions& out) {
  plan_ = std::move(plan);
  grasp_ = plan_->wrist_in_world;
  const double reach = (grasp_.translation() - settings_.limits.workspace_center).norm();
  if (reach > settings_.limits.workspace_radius)
    return fail(Outcome::PlanRejected, "the planned wrist pose is " + millimetres(reach) +
                " from the workspace centre, beyond its radius of " + millimetres(settings_.limits.workspace_radius),
                now_ns, out);
  const Eigen::Vector3d centre = goal_.request->object.pose.translation();
  const Eigen::VectorXd planned = plan_->result.final().posture.head(hand_.jointCount());
  ApproachSettings approach;
  approach.distance = settings_.sequence.approach_distance;
  approach.preshape.opening = settings_.sequence.preshape_opening;
  approach.preshape.standoff = settings_.sequence.preshape_standoff;
  approach.preshape.overshoot = settings_.sequence.overshoot;
  approach.preshape.contact_radius = plan_->contact_radius;
  approach.clearance = settings_.sequence.approach_clearance;
  approach.table_height = goal_.request->table_height;
  const Approach a = planApproach(hand_, *goal_.request->object.model, goal_.request->object.pose, grasp_, planned,
                                  open_, approach);
  std::string preshape = "pre-shape";
  for (std::size_t f = 0; f < a.fingers.size(); ++f) {
    char gap[32];
    std::snprintf(gap, sizeof gap, " (%.1f mm off)", a.fingers[f].gap * 1e3);
    preshape += (f ? ", " : " ") + hand_.finger_names[f] + " " + a.fingers[f].kind + gap;
  }
  if (!a.found) return fail(Outcome::PlanRejected, a.description + "; " + preshape, now_ns, out);
  approach_ = a.description + "; " + preshape;
  out.events.push_back("approach " + approach_);
  pregrasp_ = a.pregrasp;
  above_ = a.above;
  preshape_ = a.preshape;
  lifted_ = liftedPose(grasp_, settings_.sequence.lift_height);
  lifted_centre_ = centre + Eigen::Vector3d(0.0, 0.0, settings_.sequence.lift_height);
  closing_target_ = closingTarget(hand_, preshape_, planned, settings_.sequence.overshoot, settings_.min_finger_overshoot);
  // Rise to the safe height and turn there, travel above the pre-grasp pose, come down to it.
  turn_pose_ = pregrasp_;
  turn_pose_.translation() = start_wrist_.translation();
  turn_pose_.translation().z() = std::max(start_wrist_.translation().z(), a.safe_height);
  enter(GraspState::Reaching, now_ns, out);
  commandLoop(control::HandMode::MoveTo, preshape_, settings_.limits.motor_speed, out);
  commandArm(turn_pose_, false, out);
}

void GraspSequencer::onReaching(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  if (phase_ == 0 && armAt(turn_pose_, s) && handAt(preshape_, s)) {
    phase_ = 1;
    commandArm(above_, false, out);
  } else if (phase_ == 1 && armAt(above_, s)) {
    phase_ = 2;
    commandArm(pregrasp_, false, out);
  } else if (phase_ == 2 && armAt(pregrasp_, s)) {
    phase_ = 3;
    commandArm(grasp_, true, out);
  } else if (phase_ == 3 && armAt(grasp_, s)) {
    reached_grasp_ = true;
    // The fingers may move the object from here on: where the last put-down left it is past.
    if (last_put_down_ && sameObject(last_put_down_->dimensions, goal_.request->object.dimensions)) last_put_down_.reset();
    enter(GraspState::Closing, in.now_ns, out);
    commandLoop(control::HandMode::Close, closing_target_, settings_.limits.closing_speed, out);
    out.loop->synchronized = true;  // every finger at its planned contact at the same moment
    out.loop->has_arrive_together = true;
    const Eigen::VectorXd& planned = plan_->result.final().posture;
    for (int j = 0; j < hand_.jointCount() && j < control::kMaxJoints; ++j)
      out.loop->arrive_together[static_cast<std::size_t>(j)] = planned[j];
    return;
  }
  if (timedOut(settings_.timeouts.reaching, in.now_ns)) {
    const Eigen::Isometry3d& target = phase_ == 0 ? turn_pose_ : phase_ == 1 ? above_ : phase_ == 2 ? pregrasp_ : grasp_;
    const PoseError e = poseError(fromWristPose(s.arm.pose), target);
    char where[160];
    std::snprintf(where, sizeof where, " in time: it is %.1f mm and %.1f° away (arm %s)", e.position * 1e3,
                  e.angle * 180.0 / 3.14159265358979323846, drivers::toString(s.arm.mode));
    if (phase_ == 0 && !handAt(preshape_, s)) std::snprintf(where, sizeof where, " in time: the hand did not pre-shape");
    const char* name = phase_ == 0 ? "turning" : phase_ == 1 ? "above-the-object" : phase_ == 2 ? "pre-grasp" : "grasp";
    fail(Outcome::Timeout, std::string("REACHING: the arm did not reach the ") + name + " pose" + where, in.now_ns, out);
  }
}

void GraspSequencer::onClosing(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  bool all = true, closed = true;
  int missed = -1;
  for (int f = 0; f < hand_.fingerCount(); ++f) {
    const control::FingerState& finger = s.fingers[static_cast<std::size_t>(f)];
    if (finger.reached_target && missed < 0) missed = f;
    all = all && finger.stopped;
    closed = closed && (finger.stopped || finger.reached_target);
  }
  // A finger that missed fails this closing. With closings left, the others close on until each
  // has stopped on the object or reached its own target: every contact they find locates the
  // object for the re-plan. Without, the hand stops closing at once.
  if (missed >= 0 && (closed || attempt_ >= settings_.sequence.grasp_attempts))
    return regraspOrFail(Outcome::FingerMissed, "finger " + hand_.finger_names[static_cast<std::size_t>(missed)] +
                         " reached its planned angle without tactile contact", s, in.now_ns, out);
  if (all) {
    enter(GraspState::Contact, in.now_ns, out);
    return;
  }
  if (timedOut(settings_.timeouts.closing, in.now_ns)) {
    std::string open;
    for (int f = 0; f < hand_.fingerCount(); ++f)
      if (!s.fingers[static_cast<std::size_t>(f)].stopped && !s.fingers[static_cast<std::size_t>(f)].reached_target)
        open += " " + hand_.finger_names[static_cast<std::size_t>(f)];
    if (missed >= 0)
      return regraspOrFail(Outcome::FingerMissed, "finger " + hand_.finger_names[static_cast<std::size_t>(missed)] +
                           " reached its planned angle without tactile contact (and no contact in time for" + open + ")", s, in.now_ns, out);
    fail(Outcome::Timeout, "CLOSING: no contact in time for" + open, in.now_ns, out);
  }
}

void GraspSequencer::onContact(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  bool valid = true;
  for (int f = 0; f < hand_.fingerCount(); ++f) valid = valid && s.fingers[static_cast<std::size_t>(f)].point_valid;
  // Let the tactile frames catch up with the stopped fingers before the contacts are taken.
  if (!valid || seconds(in.now_ns - entered_ns_) < 0.1) {
    if (timedOut(settings_.timeouts.contact, in.now_ns))
      fail(Outcome::Timeout, "CONTACT: no valid tactile centre of force on every finger", in.now_ns, out);
    return;
  }
  const Eigen::Isometry3d wrist = fromWristPose(s.arm.pose);
  const Eigen::Isometry3d given_in_hand = wrist.inverse() * goal_.request->object.pose;
  object_in_hand_ = given_in_hand;
  std::vector<Eigen::Vector3d> measured_points;
  for (int f = 0; f < hand_.fingerCount(); ++f) measured_points.push_back(toVector(s.fingers[static_cast<std::size_t>(f)].point));
  locateObject(measured_points, out);
  rest_centre_ = (wrist * object_in_hand_).translation();
  // δp_max: how far a measured contact may be from the true one (the tactile centre of force and
  // the fingertip mapping). The LP is posed on the measured contacts, so their deviation from the
  // plan (checked against the regions) is not it. Their residual off the located surface (in the
  // record) was tried as δp: for the seed's grasp it made the LP infeasible (θ_max = 2 asin(δp/2r)
  // eats the friction of the 22.5 mm cylinder), so the configured tactile uncertainty is used.
  contact_uncertainty_ = goal_.contact_uncertainty.value_or(settings_.uncertainty.contact_uncertainty);
  // The regions are on the object's surface: each measured contact, on the located object, is
  // compared with its planned one on the object as given (a nudged object moves both alike).
  // Outside is a verdict only beyond the region plus δp: nearer, the true contact may be inside,
  // and the force LP, posed on the measured contacts with that δp, decides whether it holds.
  const double region = std::max(goal_.request->settings.problem.deviation_radius, settings_.contact_region_floor);
  const double allowed = region + contact_uncertainty_;
  double worst = 0.0;
  int worst_finger = 0;
  record_contacts_ = config::Json::array();
  for (int f = 0; f < hand_.fingerCount(); ++f) {
    const Eigen::Vector3d planned = wrist.inverse() * Eigen::Vector3d(plan_->contacts.col(f));
    const Eigen::Vector3d& measured = measured_points[static_cast<std::size_t>(f)];
    const double in_hand = (measured - planned).norm();
    const double d = (object_in_hand_.inverse() * measured - given_in_hand.inverse() * planned).norm();
    if (d > worst) {
      worst = d;
      worst_finger = f;
    }
    config::Json q = config::Json::array(), planned_q = config::Json::array();
    for (int k = 0; k < hand_.fingers[static_cast<std::size_t>(f)].actuated_count; ++k) {
      q.push_back(s.joint_position[static_cast<std::size_t>(hand_.jointOffset(f) + k)]);
      planned_q.push_back(plan_->result.final().posture[hand_.jointOffset(f) + k]);
    }
    const control::FingerState& finger = s.fingers[static_cast<std::size_t>(f)];
    record_contacts_.push_back(config::Json{{"finger", hand_.finger_names[static_cast<std::size_t>(f)]},
                                            {"joint_angles_rad", q},
                                            {"planned_joint_angles_rad", planned_q},
                                            {"tactile_centroid_m", config::Json::array({finger.centroid_x, finger.centroid_y})},
                                            {"tactile_load", finger.load},
                                            {"measured_in_hand", config::vectorJson(measured)},
                                            {"planned_in_hand", config::vectorJson(planned)},
                                            {"deviation_in_hand_m", in_hand},
                                            {"deviation_m", d}});
  }
  if (worst > allowed)
    return regraspOrFail(Outcome::ContactOutsideRegion, "finger " + hand_.finger_names[static_cast<std::size_t>(worst_finger)] +
                         ": the measured contact is " + millimetres(worst) + " from the planned one on the object, outside its region of " +
                         millimetres(region) + " by more than its own uncertainty of " + millimetres(contact_uncertainty_), s, in.now_ns, out);
  startForceTask(out);
  enter(GraspState::Force, in.now_ns, out);
}

void GraspSequencer::locateObject(const std::vector<Eigen::Vector3d>& contacts, SequencerActions& out) {
  const PositionFit fit = fitObjectPosition(*goal_.request->object.model, object_in_hand_, contacts);
  record_object_fit_ = config::Json{{"converged", fit.converged}, {"shift_m", fit.shift},
                                    {"contact_rms_before_m", fit.rms_before}, {"contact_rms_after_m", fit.rms_after},
                                    {"contact_worst_after_m", fit.worst_after}};
  char text[160];
  if (fit.converged) {
    object_in_hand_ = fit.object_in_hand;
    std::snprintf(text, sizeof text, "object located from the contacts: %.1f mm from its given pose (contacts off its surface: %.1f → %.1f mm RMS)",
                  fit.shift * 1e3, fit.rms_before * 1e3, fit.rms_after * 1e3);
  } else {
    std::snprintf(text, sizeof text, "object not located from the contacts (a shift of %.1f mm leaving them %.1f mm RMS off its surface is not believed): its given pose stays",
                  fit.shift * 1e3, fit.fitted_rms * 1e3);
  }
  out.events.push_back(text);
}

void GraspSequencer::startForceTask(SequencerActions& out, const Eigen::Isometry3d* turning_to) {
  auto task = std::make_shared<worker::ForceTask>();
  task->id = ++force_task_counter_;
  task->goal_id = goal_.id;
  task->task_state = state_ == GraspState::Task ? task_index_ : 0;
  if (first_force_task_ == 0 || !held_) first_force_task_ = task->id;
  task->shape = goal_.request->object.model;
  task->object_in_hand = object_in_hand_;
  task->mass = goal_.mass;
  task->friction = goal_.request->settings.problem.wrench.friction;
  task->cone_edges = goal_.request->settings.problem.wrench.cone_edges;
  task->contact_uncertainty = contact_uncertainty_;
  task->center_of_mass_uncertainty = goal_.center_of_mass_uncertainty.value_or(
      goal_.request->task ? goal_.request->task->center_of_mass_uncertainty : settings_.uncertainty.center_of_mass_uncertainty);
  task->max_fingertip_force = settings_.limits.fingertip_force;
  const Eigen::Vector3d gravity(0.0, 0.0, -9.81);
  if (state_ == GraspState::Task) {
    // The forces of a task state hold the object where it is, where it goes, and on the way.
    task->extra_gravity_hand.push_back(task_pose_.linear().transpose() * gravity);
    task->extra_gravity_hand.push_back(gravityArcApex(task_from_.linear(), task_pose_.linear(), gravity));
  } else if (turning_to != nullptr) {
    // A leg of a put-down's way back: the forces hold the object there and on the way.
    task->extra_gravity_hand.push_back(turning_to->linear().transpose() * gravity);
    task->extra_gravity_hand.push_back(gravityArcApex(wrist_.linear(), turning_to->linear(), gravity));
  }
  task_ = task;
  out.set_force_task = true;
  out.force_task = task;
  if (!held_) commandLoop(control::HandMode::Force, Eigen::VectorXd(), 0.0, out);
}

void GraspSequencer::onForce(const SequencerInputs& in, SequencerActions& out) {
  if (phase_ == 0 && in.forces != nullptr && task_ && in.forces->task_id == task_->id) {
    if (!in.forces->applied) {
      last_failed_answer_ = std::make_shared<worker::ForceAnswer>(*in.forces);
      return fail(Outcome::ForceInfeasible, in.forces->reason, in.now_ns, out);
    }
    forces_ = std::make_shared<worker::ForceAnswer>(*in.forces);
    recordForces(0, *in.forces);
    held_ = true;
    phase_ = 1;  // the loop applies them: the flexible joints wind up to the torques
    settled_since_ = in.now_ns;
  }
  if (phase_ == 1) {
    if (!takeResolve(in, out, "FORCE")) return;
    // Lift only once the forces are built up and every finger still touches: lifting while
    // they wind up drags the object through the fingers.
    bool touching = true;
    for (int f = 0; f < hand_.fingerCount(); ++f) touching = touching && in.loop->fingers[static_cast<std::size_t>(f)].contact;
    if (touching && seconds(in.now_ns - settled_since_) >= settings_.sequence.force_ramp_time + settings_.sequence.settle_time) {
      enter(GraspState::Holding, in.now_ns, out);
      commandLoop(control::HandMode::Force, Eigen::VectorXd(), 0.0, out, true);
      commandArm(lifted_, true, out);
      return;
    }
  }
  if (timedOut(settings_.timeouts.force, in.now_ns))
    fail(Outcome::Timeout, phase_ == 0 ? "FORCE: no force solution in time"
                                       : "FORCE: not every finger kept its contact while the forces built up",
         in.now_ns, out);
}

void GraspSequencer::recordForces(int task_state, const worker::ForceAnswer& a) {
  config::Json fingers = config::Json::array();
  for (std::size_t f = 0; f < a.forces.size() && f < a.normals.size() && f < a.points.size(); ++f) {
    const double fn = a.forces[f].dot(a.normals[f]);
    fingers.push_back(config::Json{{"finger", hand_.finger_names[f]},
                                   {"force_on_object_n", config::vectorJson(a.forces[f])},
                                   {"inward_normal", config::vectorJson(a.normals[f])},
                                   {"point_in_hand_m", config::vectorJson(a.points[f])},
                                   {"normal_force_n", fn},
                                   {"tangential_force_n", (a.forces[f] - fn * a.normals[f]).norm()}});
  }
  record_forces_.push_back(config::Json{{"task_state", task_state},
                                        {"sum_normal_force_n", a.sum_normal_force},
                                        {"reduced_friction", a.reduced_friction},
                                        {"wrenches", a.wrenches},
                                        {"fingers", fingers},
                                        {"problem", a.problem ? config::forceProblemJson(*a.problem) : config::Json()}});
}

bool GraspSequencer::takeResolve(const SequencerInputs& in, SequencerActions& out, const std::string& where) {
  if (in.forces != nullptr && task_ && in.forces->task_id == task_->id) {
    if (in.forces->applied) {
      forces_ = std::make_shared<worker::ForceAnswer>(*in.forces);
      unverified_since_ = 0;
    } else {
      ++failed_resolves_;
      last_failed_answer_ = std::make_shared<worker::ForceAnswer>(*in.forces);
      last_resolve_failure_ = in.forces->reason;
      if (unverified_since_ == 0) {
        unverified_since_ = in.now_ns;
        out.events.push_back(where + ": a re-solve failed, the last verified forces hold: " + in.forces->reason);
      }
    }
  }
  if (unverified_since_ != 0 && seconds(in.now_ns - unverified_since_) > settings_.timeouts.force) {
    char span[48];
    std::snprintf(span, sizeof span, " for %.1f s: ", settings_.timeouts.force);
    fail(Outcome::ForceInfeasible, where + ": no feasible forces for the measured contacts" + span + last_resolve_failure_,
         in.now_ns, out);
    return false;
  }
  return true;
}

void GraspSequencer::onHolding(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  if (!takeResolve(in, out, "HOLDING")) return;
  const double hold = goal_.hold_time.value_or(settings_.sequence.hold_time);
  if (phase_ == 0 && armAt(lifted_, s)) {
    phase_ = 1;
    settled_since_ = in.now_ns;
  } else if (phase_ == 1 && seconds(in.now_ns - settled_since_) >= settings_.sequence.settle_time + hold) {
    const bool task = goal_.request->task && !goal_.skip_task && goal_.request->task->gravity.size() > 1;
    if (!task) return enter(GraspState::Release, in.now_ns, out);
    enter(GraspState::Task, in.now_ns, out);
    task_index_ = 0;
    turned_through_.assign(1, lifted_);
    nextTaskState(in.now_ns, out);
    return;
  }
  if (phase_ == 0 && timedOut(settings_.timeouts.holding, in.now_ns))
    fail(Outcome::Timeout, "HOLDING: the arm did not lift the object in time", in.now_ns, out);
}

void GraspSequencer::nextTaskState(std::int64_t now_ns, SequencerActions& out) {
  ++task_index_;
  const auto& gravity = goal_.request->task->gravity;
  if (task_index_ >= static_cast<int>(gravity.size())) {
    enter(GraspState::Release, now_ns, out);
    return;
  }
  const Eigen::Matrix3d object_in_world = goal_.request->object.pose.linear();
  const Eigen::Matrix3d turn = taskRotation(object_in_world, gravity.front(), gravity[static_cast<std::size_t>(task_index_)]);
  task_from_ = task_index_ == 1 ? lifted_ : task_pose_;
  task_pose_ = rotatedAbout(lifted_, lifted_centre_, turn);
  out.events.push_back("task state " + std::to_string(task_index_) + " of " + std::to_string(gravity.size() - 1));
  phase_ = 0;
  entered_ns_ = now_ns;
  startForceTask(out);
}

void GraspSequencer::onTask(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  if (phase_ > 0 && !takeResolve(in, out, "TASK state " + std::to_string(task_index_))) return;
  if (phase_ == 0 && in.forces != nullptr && task_ && in.forces->task_id == task_->id) {
    // The first answer of a new task state must hold it before the arm turns there.
    if (!in.forces->applied) {
      last_failed_answer_ = std::make_shared<worker::ForceAnswer>(*in.forces);
      return fail(Outcome::ForceInfeasible, "task state " + std::to_string(task_index_) + ": " + in.forces->reason, in.now_ns, out);
    }
    forces_ = std::make_shared<worker::ForceAnswer>(*in.forces);
    unverified_since_ = 0;  // verified for the new state
    recordForces(task_index_, *in.forces);
    phase_ = 1;
    commandArmTurn(task_from_, task_pose_, lifted_centre_, out);
  }
  if (phase_ == 1 && armAt(task_pose_, s)) {
    phase_ = 2;
    turned_through_.push_back(task_pose_);  // a put-down turns it back through here
    settled_since_ = in.now_ns;
  } else if (phase_ == 2 &&
             seconds(in.now_ns - settled_since_) >= settings_.sequence.settle_time + goal_.hold_time.value_or(settings_.sequence.hold_time)) {
    nextTaskState(in.now_ns, out);
    return;
  }
  if (timedOut(settings_.timeouts.task_state, in.now_ns))
    fail(Outcome::Timeout, "TASK: state " + std::to_string(task_index_) + " not reached in time", in.now_ns, out);
}

config::Json GraspSequencer::recordJson(std::int64_t now_ns) const {
  config::Json r;
  r["goal"] = goal_.id;
  r["outcome"] = std::string(toString(outcome_));
  r["cause"] = cause_;
  r["duration_s"] = seconds(now_ns - goal_start_ns_);
  config::Json states = config::Json::array();
  for (const auto& [name, t] : state_times_) states.push_back(config::Json{{"state", name}, {"at_s", t}});
  r["states"] = states;
  if (plan_) {
    config::Json angles = config::Json::array();
    const Eigen::VectorXd& v = plan_->result.final().posture;
    for (int j = 0; j < hand_.jointCount(); ++j) angles.push_back(v[j]);
    const Eigen::Quaterniond q(plan_->wrist_in_world.linear());
    r["plan"] = config::Json{{"feasible", plan_->result.feasible},
                             {"joint_angles_rad", angles},
                             {"wrist_position", config::vectorJson(plan_->wrist_in_world.translation())},
                             {"wrist_orientation", config::Json::array({q.w(), q.x(), q.y(), q.z()})},
                             {"q_distance", plan_->result.final().q_distance},
                             {"compatibility_index", plan_->result.final().compatibility},
                             {"planner_seconds", plan_->seconds}};
    if (!plan_->pad_tilt.empty()) {  // planned here (a supplied plan does not carry it)
      config::Json tilts = config::Json::array();
      for (const double t : plan_->pad_tilt) tilts.push_back(std::isnan(t) ? config::Json(nullptr) : config::Json(t / online::kRadiansPerDegree));
      r["plan"]["pad_tilt_deg"] = tilts;
    }
  }
  r["approach"] = approach_;
  r["contacts"] = record_contacts_;
  r["contact_uncertainty_m"] = contact_uncertainty_;
  r["failed_resolves"] = failed_resolves_;
  if (forces_) {
    config::Json forces = config::Json::array();
    for (std::size_t f = 0; f < forces_->forces.size(); ++f)
      forces.push_back(config::Json{{"force_in_hand", config::vectorJson(forces_->forces[f])},
                                    {"normal_in_hand", config::vectorJson(forces_->normals[f])},
                                    {"joint_torques", config::vectorJson(forces_->torques[f])}});
    r["forces"] = config::Json{{"applied", forces_->applied},
                               {"reason", forces_->reason},
                               {"per_finger", forces},
                               {"sum_normal_force", forces_->sum_normal_force},
                               {"reduced_friction", forces_->reduced_friction},
                               {"solve_seconds", forces_->solve_seconds}};
  }
  r["force_solutions"] = record_forces_;
  r["way_back"] = record_way_back_;
  if (last_failed_answer_)
    r["failed_force_solve"] = config::Json{
        {"reason", last_failed_answer_->reason},
        {"problem", last_failed_answer_->problem ? config::forceProblemJson(*last_failed_answer_->problem) : config::Json()}};
  r["object_fit"] = record_object_fit_;
  r["attempts"] = record_attempts_;
  if (goal_.request) {
    r["object"] = config::Json{{"pose_source", std::string(toString(goal_.pose_source))},
                               {"pose", config::poseJson(goal_.request->object.pose)},
                               {"put_down_pose", record_put_down_}};
    if (goal_.observed) r["object"]["observed"] = config::Json{{"source", goal_.observed->source}, {"age_s", goal_.observed->age}};
  }
  return r;
}

}  // namespace graspd::sequencer
