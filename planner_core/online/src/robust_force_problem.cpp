// Validation and descriptions for the robust-force problem.
#include "planner_online/robust_force_problem.hpp"

#include <cmath>

#include "planner_online/friction_cone.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::online {

void validateRobustForceProblem(const RobustForceProblem& problem) {
  if (problem.contacts.size() < 2) {
    throw InvalidInput("contacts", "needs at least 2 contacts to hold an object, got " +
                                       std::to_string(problem.contacts.size()));
  }
  for (std::size_t i = 0; i < problem.contacts.size(); ++i) {
    const FingerContact& c = problem.contacts[i];
    const std::string prefix = "contacts[" + std::to_string(i) + "]";
    if (!c.position.allFinite())
      throw InvalidInput(prefix + ".position", "must be three finite numbers (m)");
    if (!c.normal.allFinite() || std::abs(c.normal.norm() - 1.0) > 1e-6) {
      throw InvalidInput(prefix + ".normal", "must be a finite unit vector into the object");
    }
    if (c.jacobian.cols() == 0 || !c.jacobian.allFinite()) {
      throw InvalidInput(prefix + ".jacobian", "must be a finite 3 × n matrix with n ≥ 1");
    }
    if (c.torque_limits.size() != c.jacobian.cols()) {
      throw InvalidInput(prefix + ".torque_limits", "needs one limit per Jacobian column (" +
                                                        std::to_string(c.jacobian.cols()) +
                                                        "), got " +
                                                        std::to_string(c.torque_limits.size()));
    }
    for (Eigen::Index k = 0; k < c.torque_limits.size(); ++k) {
      if (!std::isfinite(c.torque_limits[k]) || !(c.torque_limits[k] > 0.0)) {
        throw InvalidInput(prefix + ".torque_limits", "must be finite and > 0 (N·m)");
      }
    }
  }
  if (!problem.center_of_mass.allFinite())
    throw InvalidInput("center_of_mass", "must be three finite numbers (m)");
  if (problem.wrenches.cols() == 0)
    throw InvalidInput("wrenches", "needs at least one external wrench");
  if (!problem.wrenches.allFinite())
    throw InvalidInput("wrenches", "must contain finite numbers only");
  validateFriction(problem.friction, "friction");
  validateConeEdges(problem.cone_edges, "cone_edges");
  if (!std::isfinite(problem.contact_uncertainty) || problem.contact_uncertainty < 0.0) {
    throw InvalidInput("contact_uncertainty", "must be a finite length ≥ 0 (m)");
  }
  if (problem.contact_uncertainty > 0.0) {
    if (!std::isfinite(problem.curvature_radius) || !(problem.curvature_radius > 0.0)) {
      throw InvalidInput("curvature_radius",
                         "must be a finite radius > 0 (m) when contact_uncertainty > 0");
    }
    if (problem.contact_uncertainty > 2.0 * problem.curvature_radius) {
      throw InvalidInput("contact_uncertainty", "cannot exceed the curvature diameter 2r");
    }
  }
}

Eigen::MatrixXd forceGraspMatrix(const RobustForceProblem& p) {
  const int nc = static_cast<int>(p.contacts.size());
  Eigen::MatrixXd g(6, 3 * nc);
  for (int i = 0; i < nc; ++i) {
    g.block<3, 3>(0, 3 * i).setIdentity();
    g.block<3, 3>(3, 3 * i) = crossMatrix(p.contacts[i].position - p.center_of_mass);
  }
  return g;
}

std::string describe(const ForceConstraint& c) {
  const std::string where = "contact " + std::to_string(c.contact);
  const std::string wrench = " under wrench " + std::to_string(c.wrench);
  switch (c.kind) {
    case ForceConstraint::Kind::Friction:
      return "friction (face " + std::to_string(c.index) + ") at " + where + wrench;
    case ForceConstraint::Kind::TorqueUpper:
      return "upper torque limit of joint " + std::to_string(c.index) + " at " + where + wrench;
    case ForceConstraint::Kind::TorqueLower:
      return "lower torque limit of joint " + std::to_string(c.index) + " at " + where + wrench;
  }
  return "unknown constraint";
}

std::string_view toString(ForceConstraint::Kind kind) noexcept {
  switch (kind) {
    case ForceConstraint::Kind::Friction:
      return "friction";
    case ForceConstraint::Kind::TorqueUpper:
      return "torque_upper";
    case ForceConstraint::Kind::TorqueLower:
      return "torque_lower";
  }
  return "unknown";
}

std::string_view toString(RobustForceResult::Status status) noexcept {
  switch (status) {
    case RobustForceResult::Status::Feasible:
      return "feasible";
    case RobustForceResult::Status::Infeasible:
      return "infeasible";
    case RobustForceResult::Status::FrictionTooLow:
      return "friction_too_low";
    case RobustForceResult::Status::CannotBalance:
      return "cannot_balance";
    case RobustForceResult::Status::SolverFailure:
      return "solver_failure";
  }
  return "unknown";
}

}  // namespace graspd::online
