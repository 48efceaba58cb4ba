// The offline planner works in the real-time library's vocabulary: wrenches, contacts,
// friction cones, hand models and their kinematics live in namespace graspd::online
// (planner_online, Eigen only) and are named here, in namespace graspd::planner, without
// qualification. Nothing of the planner goes the other way: planner_online never sees it.
#pragma once

#include "planner_online/invalid_input.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {
using namespace graspd::online;  // NOLINT(google-build-using-namespace): one vocabulary
// Declared, not only made visible: the directive above puts online's names in graspd's scope
// for lookup, where the DDS types of graspd.idl (graspd::Vector3, …) would make them ambiguous.
using graspd::online::Vector3;
}  // namespace graspd::planner
