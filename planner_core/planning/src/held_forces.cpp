// The force problem at the plan's contacts; see held_forces.hpp.
#include "planner/held_forces.hpp"

#include <algorithm>
#include <cmath>

#include "planner_online/external_wrench_set.hpp"
#include "planner_online/force_optimizer.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

namespace {

// Contacts, centre, friction and limits: everything of the problem but its wrenches.
online::RobustForceProblem plannedContactProblem(const HandPosture& posture, const ObjectShape& shape, const Vector3& centre,
                                                 double friction, int cone_edges, const HeldForces& held,
                                                 double contact_radius) {
  online::RobustForceProblem p;
  p.center_of_mass = centre;
  p.friction = friction;
  p.cone_edges = cone_edges;
  p.contact_uncertainty = held.contact_uncertainty;
  double radius = 1e9;
  const HandModel& hand = posture.hand();
  for (int f = 0; f < hand.fingerCount(); ++f) {
    online::FingerContact c;
    const FingertipContact contact = fingertipContact(posture, shape, f, contact_radius, false);
    const Vector3 on_surface = shape.project(contact.point);
    c.position = contact.point;
    c.normal = contact.radius > 0.0 ? Vector3(-contact.normal) : Vector3(-shape.outwardNormal(on_surface));
    c.jacobian = contactFingerJacobian(posture, contact, f);
    const int n = hand.fingers[static_cast<std::size_t>(f)].actuated_count, offset = hand.jointOffset(f);
    c.torque_limits.resize(n);
    for (int k = 0; k < n; ++k)
      c.torque_limits[k] = offset + k < static_cast<int>(held.torque_limits.size()) ? held.torque_limits[offset + k] : 0.0;
    p.contacts.push_back(c);
    radius = std::min(radius, shape.curvatureRadius(on_surface));
  }
  p.curvature_radius = radius;
  return p;
}

// The gravities each problem holds: the hold, then each turn's two ends and its apex.
std::vector<std::vector<Vector3>> gravitiesToHold(const std::vector<Vector3>& gravity) {
  std::vector<std::vector<Vector3>> out;
  if (gravity.empty()) return out;
  out.push_back({gravity.front()});
  for (std::size_t k = 1; k < gravity.size(); ++k)
    out.push_back({gravity[k - 1], gravity[k], gravityArcApex(gravity[k - 1], gravity[k])});
  return out;
}

}  // namespace

Vector3 gravityArcApex(const Vector3& a, const Vector3& b) {
  const double cos_angle = std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0);
  // cos²(Δ/2) = (1 + cos Δ) / 2; a turn of π has no apex and is never one step of a task.
  const double cos_half_squared = std::max(0.5 * (1.0 + cos_angle), 1e-12);
  return (a + b) / (2.0 * cos_half_squared);
}

HeldForcesVerdict heldForcesAt(const HandPosture& posture, const ObjectShape& shape, const Vector3& centre,
                               double friction, int cone_edges, const HeldForces& held,
                               double contact_radius) {
  HeldForcesVerdict v;
  online::RobustForceProblem p =
      plannedContactProblem(posture, shape, centre, friction, cone_edges, held, contact_radius);
  std::vector<Vector3> offsets{Vector3::Zero()};
  if (held.center_of_mass_uncertainty > 0.0)
    for (const Vector3& corner :
         online::centerOfMassSamples(centerOfMassHalfWidths(shape, held.center_of_mass_uncertainty), 2))
      offsets.push_back(corner);
  online::ForceOptimizer optimizer;
  const std::vector<std::vector<Vector3>> states = gravitiesToHold(held.gravity);
  const HandModel& hand = posture.hand();
  for (std::size_t k = 0; k < states.size(); ++k) {
    p.wrenches = online::weightWrenches(held.mass, states[k], offsets);
    online::RobustForceResult r;
    try {
      r = optimizer.solve(p);
    } catch (const online::InvalidInput& e) {
      r.reason = std::string("the force problem is refused: ") + e.what();
    }
    if (!r.feasible()) {
      v.failed_state = static_cast<int>(k);
      v.reason = std::string(online::toString(r.status)) + ": " + r.reason;
      return v;
    }
    v.sum_normal_force = std::max(v.sum_normal_force, r.sum_normal_force);
    for (Eigen::Index l = 0; l < r.contact_forces.cols(); ++l) {
      const online::WrenchForces forces = online::wrenchForces(p, r, static_cast<int>(l));
      for (std::size_t f = 0; f < forces.torques.size(); ++f)
        for (Eigen::Index j = 0; j < forces.torques[f].size(); ++j) {
          const double fraction = std::abs(forces.torques[f][j]) / p.contacts[f].torque_limits[j];
          if (fraction <= v.torque_fraction) continue;
          v.torque_fraction = fraction;
          v.tightest_joint = hand.finger_names[f] + " joint " + std::to_string(j);
        }
    }
  }
  v.held = true;
  return v;
}

}  // namespace graspd::planner
