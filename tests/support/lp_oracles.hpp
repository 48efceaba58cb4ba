// Independent reference computations for tests, through GLPK's general LP (not DenseSimplex)
// or plain enumeration, so they share no code with what they check. (The Q-distance oracle is
// planner_core's q_distance_reference.hpp, which bench/ uses as its baseline too.)
#pragma once

#include <vector>

#include "planner_online/contact.hpp"
#include "planner_online/friction_cone.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::testing {

// max{ρ ≥ 0 : ρ u ∈ co(W)} (ray shooting from the origin), −1 if the origin is outside.
double glpkRayShoot(const online::Matrix6X& w, const online::Vector6& u);
// Distance from the origin to the nearest facet plane of co(W), by enumerating every 6-subset
// of the columns, keeping supporting hyperplanes. Exponential: small W only. Negative when the
// origin is outside; 0 when co(W) is not full-dimensional.
double bruteForceEpsilon(const online::Matrix6X& w);
// min Σ f_n over contact forces in the linearised cones (half-space form, contact-frame
// variables) with Σ G_i f_i = −external (hard finger, torque about `center`, SI). −1 if infeasible.
double glpkMinNormalForceHalfSpace(const std::vector<online::Contact>& contacts, double mu,
                                   int edges, const online::Vector3& center,
                                   const online::Vector6& external);

}  // namespace graspd::testing
