// How deep the object reaches into the solid parts of the hand — a link as a capsule, the palm
// as a plate — for the no-penetration constraint of seed eq. 5.5, measured on the whole solid
// rather than at sample points (sparse points let a plate or a link pass through the object
// between them):
//
//   capsule (segment a–b, radius r):               clearance = min_{t∈[0,1]} sd(a + t(b − a)) − r
//   plate (convex planar polygon P, half-thickness h):  clearance = min_{x∈P} sd(x) − h
//
// with sd the object's signed distance (negative inside). Every ObjectShape model is convex,
// so sd is a convex function of the point and each minimum is a convex problem: golden-section
// search along the segment (to ~1e-12 of its length), projected gradient descent over the
// polygon (to ~1e-10 m where sd is well conditioned; along a near-degenerate valley — a plate
// almost parallel to a box edge — it stops within 10 µm), with nested golden sections where
// the object reaches into the plate and sd has kinks.
// Derivative (envelope theorem): with x* the minimising point held fixed in the solid,
//   ∂clearance/∂v = ∇sd(x*)ᵀ ∂x*/∂v,
// smooth wherever the object is outside the solid's core (sd is C¹ outside a convex set).
//
// Frames and units: the shape's frame {O} for every point; m.
#pragma once

#include <span>

#include "planner/object_shape.hpp"
#include "planner/online_types.hpp"

namespace graspd::planner {

struct DeepestPoint {
  Vector3 point = Vector3::Zero();  // x*, {O}
  double signed_distance = 0.0;     // sd(x*), m
  double along = 0.0;               // segments: t* ∈ [0, 1]
};

DeepestPoint deepestPointOnSegment(const ObjectShape& shape, const Vector3& a, const Vector3& b);
// `corners`: ≥ 3 coplanar points in order around a convex polygon.
DeepestPoint deepestPointOnPolygon(const ObjectShape& shape, std::span<const Vector3> corners);

}  // namespace graspd::planner
