// Analytic object models for grasp planning (issue 3 groundwork): the seed's cylinder, and
// sphere, box and ellipsoid. Each gives what the planner and the online forces need: a surface
// map covering the whole surface, outward normals, the closest surface point and signed
// distance (for "fingertip on surface" and "no penetration"), and the smallest principal
// radius of curvature (for μ′ of the online force optimiser).
//
// Frame and units: the object frame {O}, origin at the geometric centre (the cylinder's axis is
// z), metres. Place {O} in the world with an Eigen::Isometry3d pose; the models never see it.
// Contact normals point into the object: use −outwardNormal.
#pragma once

#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "planner/online_types.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {

class ObjectShape {
 public:
  virtual ~ObjectShape() = default;
  virtual std::string_view kind() const = 0;
  // Continuous map of (u, v) ∈ [0, 1]² onto the whole surface; u wraps around when periodicU().
  virtual Vector3 surfacePoint(double u, double v) const = 0;
  virtual bool periodicU() const { return true; }
  // Closest point of the surface to p.
  virtual Vector3 project(const Vector3& p) const = 0;
  // Signed distance to the surface: negative inside, m.
  virtual double signedDistance(const Vector3& p) const = 0;
  // Outward unit normal at (or, off the surface, at the projection of) p.
  virtual Vector3 outwardNormal(const Vector3& p) const = 0;
  // Smallest principal radius of curvature at a surface point, m (+inf on flat faces).
  virtual double curvatureRadius(const Vector3& p) const = 0;
  // ∂(outwardNormal)/∂p at p (3 × 3, m⁻¹): how the normal turns as the point moves; zero on
  // flat faces. Exact derivative of outwardNormal as defined above (through the projection).
  virtual Matrix3 outwardNormalJacobian(const Vector3& p) const = 0;
  // Largest distance of a surface point from the origin of {O}, m.
  virtual double boundingRadius() const = 0;
  // Half-sizes of the smallest box around the object with the axes of {O}, m.
  virtual Vector3 halfExtents() const = 0;
};

// Half-widths, per axis of {O}, of the box the centre of mass is assumed to lie in when it is
// uncertain by `uncertainty` (m) each way: capped at the object's half extents, as the centre of
// mass of a rigid body lies inside it (a 3 cm box around a 2.25 cm cylinder's axis would put it
// outside). Throws InvalidInput naming "center_of_mass_uncertainty" when negative or not finite.
Vector3 centerOfMassHalfWidths(const ObjectShape& shape, double uncertainty);

// Gradient of signedDistance at p: (p − project(p))/d off the surface, the outward normal on
// it. Unit length.
Vector3 signedDistanceGradient(const ObjectShape& shape, const Vector3& p);

// Factories validate the dimensions (finite and > 0) and throw InvalidInput naming
// "dimensions" otherwise.
std::unique_ptr<ObjectShape> makeSphere(double radius);
std::unique_ptr<ObjectShape> makeCylinder(double radius, double height);
std::unique_ptr<ObjectShape> makeBox(const Vector3& half_extents);
std::unique_ptr<ObjectShape> makeEllipsoid(const Vector3& semi_axes);

// A discretised surface with its neighbour graph, for the independent-contact-region search.
struct SurfaceGraph {
  Matrix3X points;                           // {O}, m
  Matrix3X normals;                          // into the object, unit
  std::vector<std::vector<int>> neighbours;  // symmetric adjacency of the (u, v) grid
};

// nu × nv samples of the surface map (cell centres, so poles are never sampled twice) with
// 4-neighbour adjacency, wrapping in u where the map is periodic.
SurfaceGraph discretizeSurface(const ObjectShape& shape, int nu, int nv);

}  // namespace graspd::planner
