// Primitive wrenches of a grasp and the chain rule back to contact positions.
#include "planner_core/primitive_wrenches.hpp"

#include <cmath>

#include "planner_core/invalid_input.hpp"

namespace graspd::planner {

double defaultTorqueScale(const std::vector<Contact>& contacts, const Vector3& center) {
  double radius = 0.0;
  for (const Contact& c : contacts) radius = std::max(radius, (c.position - center).norm());
  if (!(radius > 1e-12)) {
    throw InvalidInput(
        "torque_scale",
        "cannot be derived: every contact coincides with the centre; give it explicitly (m)");
  }
  return radius;
}

void validateWrenchSpaceOptions(const std::vector<Contact>& contacts,
                                const WrenchSpaceOptions& options) {
  const int needed = minimumContactsForForceClosure(options.model);
  if (static_cast<int>(contacts.size()) < needed) {
    throw InvalidInput("contacts", std::string(toString(options.model)) +
                                       " contacts need at least " + std::to_string(needed) +
                                       " contacts to force-close an object, got " +
                                       std::to_string(contacts.size()));
  }
  if (options.model != ContactModel::Frictionless) {
    validateFriction(options.friction, "friction");
    validateConeEdges(options.cone_edges, "cone_edges");
  }
  if (!options.center.allFinite()) throw InvalidInput("center", "must be three finite numbers (m)");
  if (options.torque_scale &&
      (!std::isfinite(*options.torque_scale) || !(*options.torque_scale > 0.0))) {
    throw InvalidInput("torque_scale", "must be a finite length > 0 (m)");
  }
  if (options.model == ContactModel::SoftFinger &&
      (!std::isfinite(options.torsion) || !(options.torsion > 0.0))) {
    throw InvalidInput("torsion", "soft_finger contacts need a finite torsion coefficient > 0 (m)");
  }
}

namespace {

int wrenchesPerContact(const WrenchSpaceOptions& options) {
  switch (options.model) {
    case ContactModel::Frictionless:
      return 1;
    case ContactModel::HardFinger:
      return options.cone_edges;
    case ContactModel::SoftFinger:
      return 2 * options.cone_edges;
  }
  return 0;
}

}  // namespace

PrimitiveWrenches buildPrimitiveWrenches(const std::vector<Contact>& raw_contacts,
                                         const WrenchSpaceOptions& options) {
  const std::vector<Contact> contacts = validateContacts(raw_contacts);
  validateWrenchSpaceOptions(contacts, options);

  PrimitiveWrenches out;
  out.center = options.center;
  out.torque_scale =
      options.torque_scale ? *options.torque_scale : defaultTorqueScale(contacts, options.center);
  out.contact_count = static_cast<int>(contacts.size());
  const int per_contact = wrenchesPerContact(options);
  const int total = per_contact * out.contact_count;
  out.wrenches.resize(6, total);
  out.forces.resize(3, total);
  out.contact_of.resize(total);
  out.normal_force.resize(total);

  const double inv_rho = 1.0 / out.torque_scale;
  int col = 0;
  auto push = [&](int contact, const Vector3& s, double fn, const Vector3& arm,
                  const Vector3& extra_torque) {
    out.forces.col(col) = s;
    out.wrenches.col(col).head<3>() = s;
    out.wrenches.col(col).tail<3>() = (arm.cross(s) + extra_torque) * inv_rho;
    out.contact_of[col] = contact;
    out.normal_force[col] = fn;
    ++col;
  };

  for (int i = 0; i < out.contact_count; ++i) {
    const Contact& c = contacts[i];
    const Vector3 arm = c.position - options.center;
    if (options.model == ContactModel::Frictionless) {
      push(i, c.normal, 1.0, arm, Vector3::Zero());
      continue;
    }
    const FrictionCone cone(ContactFrame::fromNormal(c.normal), options.friction,
                            options.cone_edges, options.normalization);
    const double fn = cone.edgeNormalForce();
    for (int j = 0; j < cone.edgeCount(); ++j) {
      if (options.model == ContactModel::HardFinger) {
        push(i, cone.edges().col(j), fn, arm, Vector3::Zero());
      } else {
        const Vector3 torsion = options.torsion * fn * c.normal;
        push(i, cone.edges().col(j), fn, arm, torsion);
        push(i, cone.edges().col(j), fn, arm, -torsion);
      }
    }
  }
  return out;
}

Matrix3X positionGradient(const PrimitiveWrenches& w, const Matrix6X& wrench_gradient) {
  Matrix3X grad = Matrix3X::Zero(3, w.contact_count);
  const double inv_rho = 1.0 / w.torque_scale;
  for (int j = 0; j < w.size(); ++j) {
    const Vector3 torque_part = wrench_gradient.col(j).tail<3>();
    if (torque_part.isZero(0.0)) continue;
    // d/dp [g · ((p − c) × s)] = s × g.
    grad.col(w.contact_of[j]) += w.forces.col(j).cross(torque_part) * inv_rho;
  }
  return grad;
}

}  // namespace graspd::planner
