// FingertipContact: where a fingertip touches the object at a posture, as the planner models it.
//
// The seed's fingertip is a point (eq. 5.3): the chain's tip on the surface, the contact there.
// Both worlds, like the DLR/HIT II's rounded pads, touch with a sphere of radius r whose surface
// passes through the tip with the pad's outward normal n_pad: its centre c = tip − r·n_pad is
// fixed in the distal link (mocks/fingertip_sphere.hpp). That sphere touches the object when
//     sd(c) = r,   at   p = c − r·n(c)   (n = ∇sd: from the closest surface point towards c),
// so p = project(c) there, and n is the contact normal also where the sphere touches an edge
// (an end cap's rim), where ObjectShape's normal "at the projection" jumps. p rolls over the
// fingertip as the posture moves:
//     ∂p/∂v = (I − r·∂n/∂c)·∂c/∂v,   ∂n/∂c = ∇²sd(c) (by central differences: the shapes give
//                                    exact Hessians on their smooth faces only),
// which is not the motion of any point of the link. The force acts on the link's point under p.
// With r = 0, or a finger whose pad normal is unknown, this is the seed's point: c = p = tip.
//
// Frames and units: the object frame {O}, m. Planner thread (allocates).
#pragma once

#include <string>

#include "planner/object_shape.hpp"
#include "planner_online/hand_posture.hpp"

namespace graspd::planner {

using online::HandPosture;
using online::PointJacobian;

// m: the largest contact sphere any input may name (a request, a plan file, a supplied plan): a
// fingertip's rounding, not a ball; it bounds how far a contact may lie from its tip (2r).
inline constexpr double kMaxContactRadius = 0.02;

struct FingertipContact {
  double radius = 0.0;  // r, m (0: the tip point)
  Vector3 centre;       // c, {O}: the sphere's centre (the tip for r = 0)
  Vector3 tip;          // the chain's tip, {O}
  Vector3 point;        // p, {O}: where the sphere meets the surface when sd(c) = r
  Vector3 normal;       // n(c): outward, unit, {O}
  // ∂/∂v (3 × |v|), filled only when asked:
  PointJacobian centre_jacobian;  // of c (fixed in the distal link)
  PointJacobian tip_jacobian;     // of the tip
  PointJacobian point_jacobian;   // of p as it rolls (for how the contact moves)
};

// The contact of `finger` at the posture's last update(); radius r ≥ 0 (m).
FingertipContact fingertipContact(const HandPosture& posture, const ObjectShape& shape, int finger,
                                  double radius, bool jacobians);

// ∂n/∂c = ∇²sd at a point outside the object (3 × 3, m⁻¹), by central differences of ∇sd.
Matrix3 sphereNormalJacobian(const ObjectShape& shape, const Vector3& centre);

// Throws InvalidInput naming `field` unless 0 ≤ radius ≤ kMaxContactRadius (NaN fails).
void requireContactRadius(double radius, const std::string& field);

// The sphere radius `finger` touches with: r when its pad normal is known, else 0 (its tip).
double fingertipRadius(const online::FingerModel& finger, double radius);
// c = tip − r·n_pad in the finger's distal frame (its last DH row), for that radius.
Vector3 sphereCentreInDistal(const online::FingerModel& finger, double radius);
// c at the posture's last update(), {O} (the tip for r = 0).
Vector3 contactSphereCentre(const HandPosture& posture, int finger, double radius);

// The finger's own 3 × n_a Jacobian of the link point under p, in {O}: τ = Jᵀ f for a force f
// on the contact (the tip's, fingerJacobianInObject, for r = 0).
Eigen::Matrix3Xd contactFingerJacobian(const HandPosture& posture, const FingertipContact& contact, int finger);

}  // namespace graspd::planner
