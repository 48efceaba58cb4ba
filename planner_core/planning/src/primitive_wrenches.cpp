// Primitive wrenches of a grasp and the chain rule back to contact positions.
#include "planner/primitive_wrenches.hpp"

#include <cmath>

#include "planner_online/invalid_input.hpp"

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
  // Fewer contacts than force closure needs are still a grasp to measure (d_Q⁺ says how far
  // it is from closure); only no contact at all is not.
  if (contacts.empty()) throw InvalidInput("contacts", "needs at least one contact");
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

Matrix6X contactWrenches(const Contact& c, const WrenchSpaceOptions& options, double torque_scale) {
  const Vector3 arm = c.position - options.center;
  const double inv_rho = 1.0 / torque_scale;
  auto wrench = [&](const Vector3& s, const Vector3& extra_torque) {
    Vector6 w;
    w << s, (arm.cross(s) + extra_torque) * inv_rho;
    return w;
  };
  if (options.model == ContactModel::Frictionless) return wrench(c.normal, Vector3::Zero());
  const FrictionCone cone(ContactFrame::fromNormal(c.normal), options.friction, options.cone_edges,
                          options.normalization);
  const bool soft = options.model == ContactModel::SoftFinger;
  Matrix6X w(6, (soft ? 2 : 1) * cone.edgeCount());
  int col = 0;
  for (int j = 0; j < cone.edgeCount(); ++j) {
    if (!soft) {
      w.col(col++) = wrench(cone.edges().col(j), Vector3::Zero());
      continue;
    }
    const Vector3 torsion = options.torsion * cone.edgeNormalForce() * c.normal;
    w.col(col++) = wrench(cone.edges().col(j), torsion);
    w.col(col++) = wrench(cone.edges().col(j), -torsion);
  }
  return w;
}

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
  const double fn = options.model == ContactModel::Frictionless ||
                            options.normalization == EdgeNormalization::UnitNormal
                        ? 1.0
                        : 1.0 / std::sqrt(1.0 + options.friction * options.friction);
  for (int i = 0; i < out.contact_count; ++i) {
    const Matrix6X w = contactWrenches(contacts[i], options, out.torque_scale);
    for (int j = 0; j < per_contact; ++j) {
      const int col = per_contact * i + j;
      out.wrenches.col(col) = w.col(j);
      out.forces.col(col) = w.col(j).head<3>();
      out.contact_of[col] = i;
      out.normal_force[col] = fn;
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
