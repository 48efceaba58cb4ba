// Deterministic random grasps for property tests: contacts on a sphere or an ellipsoid with
// inward normals, and random wrench sets.
#pragma once

#include <random>
#include <vector>

#include "planner_online/contact.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::testing {

// `count` contacts on the ellipsoid with semi-axes `axes` (m), normals into the object.
std::vector<online::Contact> randomEllipsoidContacts(std::mt19937& rng, int count,
                                                     const online::Vector3& axes);
// A random unit vector.
online::Vector3 randomUnitVector(std::mt19937& rng);
// Cross-polytope ±r e_i in 6-D (12 columns).
online::Matrix6X crossPolytope(double r);

}  // namespace graspd::testing
