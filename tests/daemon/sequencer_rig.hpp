// SequencerRig: the grasp sequencer against a fake world — no threads, sockets or clock. The
// rig plays the loop, the arm and the worker: it applies each step's actions to a LoopSnapshot
// (the arm arrives where it was sent, motor commands reach their targets, closing fingers touch
// at the planned contacts) and answers plan and force requests, each behaviour switchable so a
// test can make one thing fail. Time is a counter advanced 5 ms per step.
#pragma once

#include <functional>
#include <set>
#include <vector>

#include "config/daemon_config.hpp"
#include "config/plan_request.hpp"
#include "sequencer/grasp_motion.hpp"
#include "sequencer/grasp_sequencer.hpp"
#include "support/config_paths.hpp"

namespace graspd::testing {

inline sequencer::SequencerSettings rigSettings() {
  return sequencer::sequencerSettings(config::loadDaemonConfig(configPath("sim/graspd.yaml")));
}

// A feasible plan for the seed's task request: the wrist 12 cm from the cylinder's centre, the
// five contacts on its surface; what the sequencer reads of a plan, nothing more.
inline std::shared_ptr<config::PlannedGrasp> rigPlan(const config::PlanRequest& request) {
  auto plan = std::make_shared<config::PlannedGrasp>();
  plan->result.feasible = true;
  plan->result.stage1.posture = Eigen::VectorXd::Constant(request.hand.model.jointCount() + 6, 0.4);
  plan->wrist_in_world = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d centre = request.object.pose.translation();
  plan->wrist_in_world.translation() = centre + Eigen::Vector3d(-0.12, 0.0, 0.03);
  plan->contacts.resize(3, 5);
  for (int f = 0; f < 5; ++f)
    plan->contacts.col(f) = centre + Eigen::Vector3d(-0.0225 * std::cos(0.3 * f), 0.02 * (f - 2), 0.0225 * std::sin(0.3 * f));
  return plan;
}

struct SequencerRig {
  config::HandConfig hand = config::loadHandConfig(configPath("hands/dlr_hit2.yaml"));
  sequencer::GraspSequencer seq{rigSettings(), hand};
  std::shared_ptr<config::PlanRequest> request =
      std::make_shared<config::PlanRequest>(config::readPlanRequest(configPath("scenarios/seed_cylinder_task.yaml")));
  std::shared_ptr<config::PlannedGrasp> plan = rigPlan(*request);
  control::LoopSnapshot snap{};
  std::int64_t now = 1'000'000'000;

  // Switches: what the fake world does.
  bool arm_follows = true, hand_follows = true, fingers_touch = true, points_valid = true;
  bool answer_plans = true, answer_forces = true, forces_feasible = true;
  bool plan_feasible = true;
  int missing_finger = -1;                // this finger closes without contact
  Eigen::Vector3d contact_offset = Eigen::Vector3d::Zero();  // measured − planned, {H}
  Eigen::Vector3d thumb_offset = Eigen::Vector3d::Zero();    // and for the thumb alone, on top
  int fail_force_from_task = 1 << 30;     // force tasks with this id or later are infeasible
  control::LoopFault persistent_fault = control::LoopFault::None;  // survives a reset

  // What happened.
  std::vector<sequencer::GraspState> visited{sequencer::GraspState::Idle};
  std::vector<sequencer::SequencerActions> actions;
  std::vector<Eigen::Isometry3d> arm_targets;  // MoveTo poses and each trajectory's last point
  std::vector<std::vector<drivers::TrajectoryPoint>> arm_trajectories;
  std::vector<std::shared_ptr<const worker::ForceTask>> force_tasks;
  std::vector<config::Json> records;
  int flight_dumps = 0;
  int arm_stops = 0;

  std::optional<worker::PlanAnswer> pending_plan;
  std::optional<worker::ForceAnswer> pending_force;

  SequencerRig() {
    snap.cycle = 1;
    snap.joint_count = hand.model.jointCount();
    snap.finger_count = hand.model.fingerCount();
    snap.hand_status = snap.tactile_status = snap.arm_status = drivers::CycleStatus::Ok;
    snap.arm.pose = sequencer::toWristPose(Eigen::Isometry3d(Eigen::Translation3d(0.3, 0.0, 0.45)));
    snap.arm.mode = drivers::ArmMode::Holding;
  }

  sequencer::GraspGoal goal(bool supplied_plan = false) const {
    sequencer::GraspGoal g;
    g.id = "rig";
    g.request = request;
    g.mass = 0.1;
    if (supplied_plan) g.plan = plan;
    return g;
  }

  void closeFingers() {
    const Eigen::Isometry3d wrist = sequencer::fromWristPose(snap.arm.pose);
    for (int f = 0; f < snap.finger_count; ++f) {
      control::FingerState& s = snap.fingers[static_cast<std::size_t>(f)];
      if (f == missing_finger || !fingers_touch) {
        s.reached_target = f == missing_finger;
        continue;
      }
      s.stopped = s.contact = true;
      s.point_valid = points_valid;
      const Eigen::Vector3d p = wrist.inverse() * Eigen::Vector3d(plan->contacts.col(f)) + contact_offset +
                                (f == 0 ? thumb_offset : Eigen::Vector3d::Zero());
      s.point = {p.x(), p.y(), p.z()};
    }
  }

  void applyLoop(const control::LoopCommand& c) {
    snap.command_generation = c.generation;
    snap.mode = c.mode;
    if (c.clear_fault && persistent_fault == control::LoopFault::None) snap.fault = control::LoopFault::None;
    if ((c.mode == control::HandMode::MoveTo) && hand_follows)
      for (int j = 0; j < snap.joint_count; ++j) snap.motor_command[static_cast<std::size_t>(j)] = c.target[static_cast<std::size_t>(j)];
    if (c.mode == control::HandMode::Close) closeFingers();
    if (c.mode == control::HandMode::MoveTo)
      for (auto& f : snap.fingers) f.stopped = f.reached_target = false;
  }

  void apply(const sequencer::SequencerActions& a) {
    if (a.loop) applyLoop(*a.loop);
    if (a.arm.kind == sequencer::ArmRequest::Kind::MoveTo || a.arm.kind == sequencer::ArmRequest::Kind::Trajectory) {
      arm_targets.push_back(sequencer::fromWristPose(a.arm.pose));
      if (arm_follows) snap.arm.pose = a.arm.pose;
    }
    if (a.arm.kind == sequencer::ArmRequest::Kind::Trajectory) arm_trajectories.push_back(a.arm.trajectory);
    if (a.arm.kind == sequencer::ArmRequest::Kind::Stop) ++arm_stops;
    if (a.plan_request && answer_plans) {
      worker::PlanAnswer p;
      p.goal_id = a.plan_goal;
      p.plan = *plan;
      p.plan.result.feasible = plan_feasible;
      if (!plan_feasible) p.plan.result.failure = "rhc: fingertip 3 off the surface by 2 mm";
      pending_plan = p;
    }
    if (a.set_force_task && a.force_task) {
      force_tasks.push_back(a.force_task);
      if (answer_forces) {
        worker::ForceAnswer f;
        f.task_id = a.force_task->id;
        f.applied = forces_feasible && static_cast<int>(a.force_task->id) < fail_force_from_task;
        if (!f.applied) f.reason = "infeasible: friction face 3 of contact 1";
        f.forces.assign(5, Eigen::Vector3d(0.0, 0.0, 1.0));
        f.normals.assign(5, Eigen::Vector3d(1.0, 0.0, 0.0));
        f.torques.assign(5, Eigen::VectorXd::Zero(3));
        pending_force = f;
      }
    }
    if (a.dump_flight_recorder) ++flight_dumps;
    if (a.record) records.push_back(*a.record);
  }

  void step() {
    sequencer::SequencerInputs in{now, &snap, pending_plan ? &*pending_plan : nullptr, pending_force ? &*pending_force : nullptr};
    sequencer::SequencerActions a = seq.step(in);
    pending_plan.reset();
    pending_force.reset();
    apply(a);
    actions.push_back(a);
    if (visited.back() != seq.state()) visited.push_back(seq.state());
    now += 5'000'000;
    ++snap.cycle;
  }

  // Steps until pred() holds; false if it did not within `seconds` of rig time.
  bool runUntil(const std::function<bool()>& pred, double seconds = 120.0) {
    const std::int64_t end = now + static_cast<std::int64_t>(seconds * 1e9);
    while (now < end) {
      if (pred()) return true;
      step();
    }
    return pred();
  }
  bool runUntilState(sequencer::GraspState s, double seconds = 120.0) {
    return runUntil([&] { return seq.state() == s; }, seconds);
  }
};

}  // namespace graspd::testing
