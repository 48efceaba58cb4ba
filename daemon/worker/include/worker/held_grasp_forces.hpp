// HeldGraspForces: the online force problem of a grasp as the control loop measures it (seed
// §6.2, §7.2.2 step 4): the tactile contact points on the fingertips (in {H}), the object's
// inward normals there, the finger Jacobians at the measured joint angles, the torque limits,
// and the external wrenches the forces must hold — the weight in the arm's current orientation
// (and in any orientation the task is about to reach) with the centre of mass anywhere in its
// uncertainty box. Solved by planner_online's ForceOptimizer (warm-started), checked on the
// exact cone by verifyForces, and capped by the fingertip force limit.
//
// Frames and units: the problem is posed in the hand frame {H}; gravity given in the world {W}
// is turned into {H} by the wrist orientation of the snapshot. N, N·m, m, kg.
// Runs on the worker thread (allocates; never throws for an infeasible problem).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "control/loop_interface.hpp"
#include "planner/object_shape.hpp"
#include "planner_online/force_optimizer.hpp"
#include "planner_online/hand_model.hpp"

namespace graspd::worker {

using online::Vector3;

struct ForceTask {
  std::uint64_t id = 0;  // changes when the task state changes
  std::string goal_id;   // the goal it holds the object for (answers carry it)
  int task_state = 0;    // 0: the hold, then the task's states 1 … n
  std::shared_ptr<const planner::ObjectShape> shape;
  Eigen::Isometry3d object_in_hand = Eigen::Isometry3d::Identity();  // {O} in {H}
  double mass = 0.1;                  // kg
  double friction = 0.3;              // μ
  int cone_edges = 8;
  double contact_uncertainty = 0.0;   // δp_max, m
  double center_of_mass_uncertainty = 0.0;  // m, half-width of the box around the centre (capped
                                            // at the object's half extents: planner::centerOfMassHalfWidths)
  // Gravity in {H} (m/s²) for hand orientations the forces must also hold (the next task state).
  std::vector<Vector3> extra_gravity_hand;
  double max_fingertip_force = 10.0;  // N
};

struct ForceAnswer {
  std::uint64_t task_id = 0;
  std::string goal_id;     // the task's goal and state (ForceTask)
  int task_state = 0;
  std::uint64_t setpoint_generation = 0;  // as handed to the loop (0: not handed)
  online::RobustForceResult::Status status = online::RobustForceResult::Status::SolverFailure;
  bool applied = false;         // feasible, verified on the exact cone, within the force limit
  std::string reason;           // when not applied: why
  std::vector<Vector3> forces;  // nominal wrench: per finger, on the object, {H}, N
  std::vector<Vector3> points, normals;    // the contacts solved for, {H}
  std::vector<Eigen::VectorXd> torques;    // per finger, J_iᵀ f_i, N·m
  double sum_normal_force = 0.0;           // N, worst over the set
  double reduced_friction = 0.0;           // μ′
  double worst_cone_violation = 0.0;       // N, on the exact cone (≤ 1e-7 when applied)
  double solve_seconds = 0.0;
  std::int64_t contact_time_ns = 0;        // the snapshot solved for
  int wrenches = 0;
  // The problem as solved ({H}), for the grasp record: `graspctl forces` replays it.
  std::shared_ptr<const online::RobustForceProblem> problem;
};

class HeldGraspForces {
 public:
  HeldGraspForces(const online::HandModel& hand, std::vector<double> torque_limits);

  // The problem for this snapshot (contacts whose point is not valid are left out and named in
  // `missing`). Throws nothing.
  online::RobustForceProblem problem(const ForceTask& task, const control::LoopSnapshot& snapshot,
                                     std::string& missing);
  ForceAnswer solve(const ForceTask& task, const control::LoopSnapshot& snapshot);

 private:
  online::HandModel hand_;
  std::vector<double> torque_limits_;
  std::vector<online::FingerKinematics> chains_;
  online::ForceOptimizer optimizer_;
};

}  // namespace graspd::worker
