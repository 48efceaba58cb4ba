// Benchmark inputs at the seed's size: 5 contacts, 8-edge cones, μ = 0.3.
#pragma once

#include <vector>

#include "planner/primitive_wrenches.hpp"

namespace graspd::bench {

// The five-finger cylinder grasp of config/grasps/seed_cylinder_five_finger.json.
std::vector<planner::Contact> seedCylinderContacts();
planner::WrenchSpaceOptions seedOptions();
// A force-closed 5-contact grasp on an ellipsoid whose d_Q⁻ is differentiable (found by a
// deterministic search), so "with gradient" benchmarks really compute the gradient.
std::vector<planner::Contact> differentiableFiveContactGrasp();

}  // namespace graspd::bench
