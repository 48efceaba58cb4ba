// The online force problem of a held grasp; see held_grasp_forces.hpp.
#include "worker/held_grasp_forces.hpp"

#include <chrono>
#include <cmath>

#include "planner_online/external_wrench_set.hpp"
#include "planner_online/force_verification.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::worker {

HeldGraspForces::HeldGraspForces(const online::HandModel& hand, std::vector<double> torque_limits)
    : hand_(hand), torque_limits_(std::move(torque_limits)) {
  for (const online::FingerModel& f : hand.fingers) chains_.emplace_back(f);
}

online::RobustForceProblem HeldGraspForces::problem(const ForceTask& task,
                                                    const control::LoopSnapshot& s,
                                                    std::string& missing) {
  online::RobustForceProblem p;
  const auto& o = s.arm.pose.orientation;
  const Eigen::Quaterniond wrist(o[0], o[1], o[2], o[3]);
  const Eigen::Matrix3d world_to_hand = wrist.normalized().toRotationMatrix().transpose();
  p.center_of_mass = task.object_in_hand.translation();
  p.friction = task.friction;
  p.cone_edges = task.cone_edges;
  p.contact_uncertainty = task.contact_uncertainty;
  double radius = 1e9;
  for (int f = 0; f < hand_.fingerCount(); ++f) {
    const control::FingerState& finger = s.fingers[static_cast<std::size_t>(f)];
    if (!finger.point_valid) {
      missing += (missing.empty() ? "" : ", ") + hand_.finger_names[static_cast<std::size_t>(f)];
      continue;
    }
    const Vector3 point(finger.point[0], finger.point[1], finger.point[2]);
    const Vector3 in_object = task.object_in_hand.inverse() * point;
    const Vector3 on_surface = task.shape->project(in_object);
    online::FingerContact c;
    c.position = point;
    c.normal = -(task.object_in_hand.linear() * task.shape->outwardNormal(on_surface)).normalized();
    online::FingerKinematics& chain = chains_[static_cast<std::size_t>(f)];
    const int n = chain.actuatedCount(), offset = hand_.jointOffset(f);
    (void)chain.update(std::span<const double>(s.joint_position.data() + offset, static_cast<std::size_t>(n)));
    c.jacobian.resize(3, n);
    chain.pointJacobian(static_cast<int>(chain.model().rows.size()) - 1, point, c.jacobian);
    c.torque_limits = Eigen::Map<const Eigen::VectorXd>(torque_limits_.data() + offset, n);
    p.contacts.push_back(c);
    radius = std::min(radius, task.shape->curvatureRadius(on_surface));
  }
  p.curvature_radius = radius;
  std::vector<Vector3> gravities{world_to_hand * Vector3(0.0, 0.0, -9.81)};
  for (const Vector3& g : task.extra_gravity_hand) gravities.push_back(g);
  // The nominal centre first (its forces are the ones applied), then the corners of the box
  // (the LP's worst case over a box of weights is at its corners: the wrench is linear in the offset).
  std::vector<Vector3> offsets{Vector3::Zero()};
  if (task.center_of_mass_uncertainty > 0.0) {
    const Vector3 box = planner::centerOfMassHalfWidths(*task.shape, task.center_of_mass_uncertainty);
    for (const Vector3& corner : online::centerOfMassSamples(box, 2)) offsets.push_back(corner);
  }
  p.wrenches.resize(6, static_cast<Eigen::Index>(gravities.size() * offsets.size()));
  Eigen::Index l = 0;
  for (const Vector3& g : gravities)
    for (const Vector3& d : offsets) {
      const Vector3 weight = task.mass * g;
      p.wrenches.col(l).head<3>() = weight;
      // The weight acts at c + R d: about the nominal centre c its torque is (R d) × m g.
      p.wrenches.col(l).tail<3>() = (task.object_in_hand.linear() * d).cross(weight);
      ++l;
    }
  return p;
}

ForceAnswer HeldGraspForces::solve(const ForceTask& task, const control::LoopSnapshot& s) {
  ForceAnswer a;
  a.task_id = task.id;
  a.contact_time_ns = s.tactile_time_ns;
  std::string missing;
  auto solved = std::make_shared<online::RobustForceProblem>(problem(task, s, missing));
  a.problem = solved;
  const online::RobustForceProblem& p = *solved;
  a.wrenches = static_cast<int>(p.wrenches.cols());
  for (const online::FingerContact& c : p.contacts) {
    a.points.push_back(c.position);
    a.normals.push_back(c.normal);
  }
  if (!missing.empty()) {
    a.reason = "no tactile contact point for " + missing;
    return a;
  }
  const auto t0 = std::chrono::steady_clock::now();
  online::RobustForceResult r;
  try {
    r = optimizer_.solve(p);
  } catch (const online::InvalidInput& e) {
    a.reason = std::string("force problem rejected: ") + e.what();
    return a;
  }
  a.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  a.status = r.status;
  a.reduced_friction = r.reduced_friction;
  if (!r.feasible()) {
    a.reason = std::string(online::toString(r.status)) + ": " + r.reason;
    return a;
  }
  const online::ForceVerification check = online::verifyForces(p, r);
  a.worst_cone_violation = check.worst_cone_violation;
  a.sum_normal_force = r.sum_normal_force;
  double largest = 0.0;
  for (std::size_t f = 0; f < p.contacts.size(); ++f) {
    const Eigen::Index i = static_cast<Eigen::Index>(f);
    a.forces.push_back(r.contact_forces.block<3, 1>(3 * i, 0));
    a.torques.push_back(p.contacts[f].jacobian.transpose() * a.forces.back());
    largest = std::max(largest, a.forces.back().norm());
  }
  if (!check.passed(1e-6)) {
    a.reason = "the forces fail the exact-cone check (cone " + std::to_string(check.worst_cone_violation) +
               " N, torque " + std::to_string(check.worst_torque_violation) + " N·m)";
    return a;
  }
  if (largest > task.max_fingertip_force) {
    a.reason = "a fingertip force of " + std::to_string(largest) + " N exceeds the limit of " +
               std::to_string(task.max_fingertip_force) + " N";
    return a;
  }
  a.applied = true;
  return a;
}

}  // namespace graspd::worker
