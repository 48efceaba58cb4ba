// Linearised friction cone: edges in {N} and the equivalent half-space description.
#include "planner_online/friction_cone.hpp"

#include <cmath>
#include <numbers>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

double frictionUnderNormalTilt(double mu, double tilt) {
  const double left = std::atan(mu) - tilt;  // half-angle of the cone that survives the tilt
  return left > 0.0 ? std::tan(left) : 0.0;
}

std::string_view toString(EdgeNormalization normalization) {
  return normalization == EdgeNormalization::UnitNormal ? "unit_normal" : "unit_length";
}

EdgeNormalization parseEdgeNormalization(std::string_view text, const std::string& field) {
  if (text == "unit_normal") return EdgeNormalization::UnitNormal;
  if (text == "unit_length") return EdgeNormalization::UnitLength;
  throw InvalidInput(
      field, "must be \"unit_normal\" or \"unit_length\", got \"" + std::string(text) + "\"");
}

void validateFriction(double mu, const std::string& field) {
  if (!std::isfinite(mu) || !(mu > 0.0)) {
    throw InvalidInput(
        field, "friction coefficient must be a finite number > 0, got " + std::to_string(mu));
  }
}

void validateConeEdges(int edges, const std::string& field) {
  if (edges < 3) {
    throw InvalidInput(
        field, "a linearised friction cone needs at least 3 edges, got " + std::to_string(edges));
  }
}

FrictionCone::FrictionCone(const ContactFrame& frame, double mu, int edges,
                           EdgeNormalization normalization)
    : edges_(3, edges) {
  const double scale =
      normalization == EdgeNormalization::UnitNormal ? 1.0 : 1.0 / std::sqrt(1.0 + mu * mu);
  for (int j = 0; j < edges; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / edges;
    edges_.col(j) =
        scale *
        (frame.normal + mu * (std::cos(theta) * frame.tangent + std::sin(theta) * frame.bitangent));
  }
  edge_normal_force_ = scale;
}

Eigen::MatrixX3d FrictionCone::faceInequalities(double mu, int edges) {
  Eigen::MatrixX3d faces(edges, 3);
  const double half = std::numbers::pi / edges;
  for (int j = 0; j < edges; ++j) {
    const double phi = (2 * j + 1) * half;
    faces.row(j) << mu * std::cos(half), -std::cos(phi), -std::sin(phi);
  }
  return faces;
}

}  // namespace graspd::online
