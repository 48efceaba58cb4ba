// The set of external wrenches one internal force must hold (seed §7.3.1–7.3.3): the object's
// weight for every task state, seen from the nominal centre of mass when the true one lies
// anywhere in a box of half-width δc around it.
//
// Frames and units: {N}; gravity vectors in m/s² (one per task state: the gravity direction in
// the object's frame as the task turns it), mass in kg, δc in m; wrenches (N; N·m about the
// nominal centre of mass).
#pragma once

#include <vector>

#include "planner_online/wrench_types.hpp"

namespace graspd::online {

// Offsets of a samples_per_axis³ grid over [−δc, δc]³ (27 for 3 per axis, the seed's size).
std::vector<Vector3> centerOfMassSamples(double half_width, int samples_per_axis = 3);
// The same grid over the box [−h_x, h_x] × [−h_y, h_y] × [−h_z, h_z].
std::vector<Vector3> centerOfMassSamples(const Vector3& half_widths, int samples_per_axis);

// Column (t·S + s) is the weight m·g_t applied at offset s: (m g_t; s × m g_t).
Matrix6X weightWrenches(double mass, const std::vector<Vector3>& gravity_per_state,
                        const std::vector<Vector3>& center_offsets);

}  // namespace graspd::online
