// Primitive wrenches of fingertips that touch an object's surface, with their derivatives with
// respect to the contact positions — the link between the Q-distance derivatives (q_distance.hpp)
// and the posture (hand_posture.hpp) in the planner.
//
// Each contact's normal is the surface's inward normal at the contact point, n = −N(p), so as a
// fingertip slides the normal, the contact frame (ContactFrame::fromNormal) and the cone edges
// turn with it:
//   ∂s_j/∂p = ∂s_j/∂n · ∂n/∂p,          ∂n/∂p = −ObjectShape::outwardNormalJacobian(p),
//   ∂τ_j/∂p = ( [p − c]× ∂s_j/∂p − [s_j]× ) / ρ.
// ρ and c are held fixed (options.torque_scale must be set): the planner fixes them per plan.
// Hard-finger contacts (the seed's model), either edge normalisation.
//
// Frames and units: {O}, m; wrenches in the units of primitive_wrenches.hpp.
#pragma once

#include <vector>

#include "planner/object_shape.hpp"
#include "planner/online_types.hpp"
#include "planner/primitive_wrenches.hpp"

namespace graspd::planner {

struct SurfaceContactWrenches {
  PrimitiveWrenches wrenches;                          // identical to buildPrimitiveWrenches
  std::vector<Contact> contacts;                       // positions and inward normals
  std::vector<Eigen::Matrix<double, 6, 3>> jacobians;  // column j: ∂w_j/∂p_{contact_of[j]}
};

// Throws InvalidInput unless options.model is HardFinger and options.torque_scale is set.
SurfaceContactWrenches surfaceContactWrenches(const ObjectShape& shape, const Matrix3X& positions,
                                              const WrenchSpaceOptions& options);

// Chain rule: from ∂d/∂w_j (6 × N) to ∂d/∂p_i (3 × n_contacts).
Matrix3X contactPositionGradient(const SurfaceContactWrenches& w, const Matrix6X& wrench_gradient);

}  // namespace graspd::planner
