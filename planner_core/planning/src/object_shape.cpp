// Sphere, cylinder, box and ellipsoid surfaces; see object_shape.hpp.
#include "planner/object_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

namespace {

// √(x² + y²): std::hypot guards against overflow at the cost of a slow library call, and the
// planner evaluates signed distances millions of times at metre scales where it cannot occur.
double planarNorm(double x, double y) {
  return std::sqrt(x * x + y * y);
}

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

void requirePositive(double value, const char* what) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw InvalidInput("dimensions", std::string(what) + " must be a finite length > 0 (m)");
  }
}

// Unit sphere map: u around z, v from the south pole to the north pole.
Vector3 sphereDirection(double u, double v) {
  const double azimuth = 2.0 * kPi * u, polar = kPi * (1.0 - v);
  return Vector3(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                 std::cos(polar));
}

class Sphere final : public ObjectShape {
 public:
  explicit Sphere(double r) : r_(r) {}
  std::string_view kind() const override { return "sphere"; }
  Vector3 surfacePoint(double u, double v) const override { return r_ * sphereDirection(u, v); }
  Vector3 project(const Vector3& p) const override { return r_ * direction(p); }
  double signedDistance(const Vector3& p) const override { return p.norm() - r_; }
  Vector3 outwardNormal(const Vector3& p) const override { return direction(p); }
  double curvatureRadius(const Vector3&) const override { return r_; }
  Matrix3 outwardNormalJacobian(const Vector3& p) const override {
    const double len = p.norm();
    if (len == 0.0) return Matrix3::Zero();
    const Vector3 n = p / len;
    return (Matrix3::Identity() - n * n.transpose()) / len;
  }
  double boundingRadius() const override { return r_; }
  Vector3 halfExtents() const override { return Vector3::Constant(r_); }

 private:
  static Vector3 direction(const Vector3& p) {
    return p.norm() > 0 ? Vector3(p.normalized()) : Vector3::UnitZ();
  }
  double r_;
};

class Cylinder final : public ObjectShape {
 public:
  Cylinder(double r, double h) : r_(r), half_(h / 2) {}
  std::string_view kind() const override { return "cylinder"; }
  // v: bottom cap (centre → rim), side (bottom → top), top cap (rim → centre), in proportion to
  // their lengths so the samples are evenly spread.
  Vector3 surfacePoint(double u, double v) const override {
    const double total = 2 * r_ + 2 * half_, s = v * total;
    const Vector3 radial(std::cos(2 * kPi * u), std::sin(2 * kPi * u), 0.0);
    if (s < r_) return s * radial + Vector3(0, 0, -half_);
    if (s < r_ + 2 * half_) return r_ * radial + Vector3(0, 0, s - r_ - half_);
    return (total - s) * radial + Vector3(0, 0, half_);
  }
  Vector3 project(const Vector3& p) const override {
    const double rho = planarNorm(p.x(), p.y());
    const Vector3 radial = rho > 0 ? Vector3(p.x() / rho, p.y() / rho, 0.0) : Vector3::UnitX();
    const double z = std::clamp(p.z(), -half_, half_);
    if (signedDistance(p) > 0)
      return std::min(rho, r_) * radial + Vector3(0, 0, z);  // outside: clamp
    // Inside: the nearest of the side and the two caps.
    const double to_side = r_ - rho, to_top = half_ - p.z(), to_bottom = p.z() + half_;
    if (to_side <= std::min(to_top, to_bottom)) return r_ * radial + Vector3(0, 0, p.z());
    return Vector3(p.x(), p.y(), to_top < to_bottom ? half_ : -half_);
  }
  double signedDistance(const Vector3& p) const override {
    const double dr = planarNorm(p.x(), p.y()) - r_, dz = std::abs(p.z()) - half_;
    const double outside = planarNorm(std::max(dr, 0.0), std::max(dz, 0.0));
    return outside > 0 ? outside : std::max(dr, dz);
  }
  Vector3 outwardNormal(const Vector3& p) const override {
    const Vector3 q = project(p);
    const double rho = planarNorm(q.x(), q.y());
    const bool on_cap = std::abs(std::abs(q.z()) - half_) < 1e-12 && rho < r_ - 1e-12;
    if (on_cap) return Vector3(0, 0, q.z() > 0 ? 1.0 : -1.0);
    return rho > 0 ? Vector3(q.x() / rho, q.y() / rho, 0.0) : Vector3::UnitX();
  }
  double curvatureRadius(const Vector3& p) const override {
    const Vector3 q = project(p);
    const bool on_cap =
        std::abs(std::abs(q.z()) - half_) < 1e-12 && planarNorm(q.x(), q.y()) < r_ - 1e-12;
    return on_cap ? kInf : r_;
  }
  // The side normal is the radial direction of p itself (the projection keeps it); caps are flat.
  Matrix3 outwardNormalJacobian(const Vector3& p) const override {
    const Vector3 q = project(p);
    const double rho_q = planarNorm(q.x(), q.y());
    const bool on_cap = std::abs(std::abs(q.z()) - half_) < 1e-12 && rho_q < r_ - 1e-12;
    const double rho = planarNorm(p.x(), p.y());
    Matrix3 d = Matrix3::Zero();
    if (on_cap || rho == 0.0) return d;
    const Eigen::Vector2d radial(p.x() / rho, p.y() / rho);
    d.topLeftCorner<2, 2>() = (Eigen::Matrix2d::Identity() - radial * radial.transpose()) / rho;
    return d;
  }
  double boundingRadius() const override { return planarNorm(r_, half_); }
  Vector3 halfExtents() const override { return Vector3(r_, r_, half_); }

 private:
  double r_, half_;
};

class Box final : public ObjectShape {
 public:
  explicit Box(const Vector3& half) : half_(half) {}
  std::string_view kind() const override { return "box"; }
  // Central projection of the sphere map onto the box: continuous and onto.
  Vector3 surfacePoint(double u, double v) const override {
    const Vector3 d = sphereDirection(u, v);
    const double t = 1.0 / (d.cwiseAbs().cwiseQuotient(half_)).maxCoeff();
    return t * d;
  }
  Vector3 project(const Vector3& p) const override {
    if (signedDistance(p) > 0) return p.cwiseMax(-half_).cwiseMin(half_);
    int axis;
    (half_ - p.cwiseAbs()).minCoeff(&axis);
    Vector3 q = p;
    q[axis] = p[axis] >= 0 ? half_[axis] : -half_[axis];
    return q;
  }
  double signedDistance(const Vector3& p) const override {
    const Vector3 d = p.cwiseAbs() - half_;
    const double outside = d.cwiseMax(0.0).norm();
    return outside > 0 ? outside : d.maxCoeff();
  }
  Vector3 outwardNormal(const Vector3& p) const override {
    const Vector3 q = project(p);
    int axis;
    (q.cwiseAbs() - half_).maxCoeff(&axis);  // the face the point is on (first of ties on edges)
    Vector3 n = Vector3::Zero();
    n[axis] = q[axis] >= 0 ? 1.0 : -1.0;
    return n;
  }
  double curvatureRadius(const Vector3&) const override { return kInf; }
  Matrix3 outwardNormalJacobian(const Vector3&) const override { return Matrix3::Zero(); }
  double boundingRadius() const override { return half_.norm(); }
  Vector3 halfExtents() const override { return half_; }

 private:
  Vector3 half_;
};

class Ellipsoid final : public ObjectShape {
 public:
  explicit Ellipsoid(const Vector3& axes) : a_(axes) {}
  std::string_view kind() const override { return "ellipsoid"; }
  Vector3 surfacePoint(double u, double v) const override {
    return a_.cwiseProduct(sphereDirection(u, v));
  }
  // Closest point: x_i = a_i² p_i / (a_i² + t) with t the root of Σ (a_i p_i / (a_i² + t))² = 1,
  // found by bisection on the monotone function (robust for points inside and outside).
  Vector3 project(const Vector3& p) const override {
    if (p.norm() == 0.0) {
      int axis;
      a_.minCoeff(&axis);
      Vector3 q = Vector3::Zero();
      q[axis] = a_[axis];
      return q;
    }
    const Vector3 a2 = a_.cwiseProduct(a_);
    return a2.cwiseProduct(p).cwiseQuotient(a2 + Vector3::Constant(projectionRoot(p)));
  }
  double signedDistance(const Vector3& p) const override {
    const double d = (p - project(p)).norm();
    return p.cwiseQuotient(a_).squaredNorm() < 1.0 ? -d : d;
  }
  Vector3 outwardNormal(const Vector3& p) const override {
    const Vector3 q = project(p);
    return q.cwiseQuotient(a_.cwiseProduct(a_)).normalized();
  }
  // Principal curvatures: eigenvalues of the shape operator P H P / ‖∇F‖ on the tangent plane,
  // F = Σ x_i²/a_i² − 1, H = ∇²F, P the tangent projector.
  double curvatureRadius(const Vector3& p) const override {
    const Vector3 q = project(p);
    const Vector3 grad = 2.0 * q.cwiseQuotient(a_.cwiseProduct(a_));
    const Vector3 n = grad.normalized();
    const Matrix3 proj = Matrix3::Identity() - n * n.transpose();
    const Matrix3 hessian = (2.0 * a_.cwiseProduct(a_).cwiseInverse()).asDiagonal();
    const Matrix3 shape = proj * hessian * proj / grad.norm();
    const double kmax = Eigen::SelfAdjointEigenSolver<Matrix3>(shape).eigenvalues().maxCoeff();
    return 1.0 / kmax;
  }
  // N(q(p)): the implicit-function derivative of the projection root t(p), then of the
  // normalised gradient of F at q.
  Matrix3 outwardNormalJacobian(const Vector3& p) const override {
    if (p.norm() == 0.0) return Matrix3::Zero();
    const Vector3 a2 = a_.cwiseProduct(a_);
    const double t = projectionRoot(p);
    const Vector3 den = a2 + Vector3::Constant(t);
    double dg_dt = 0.0;
    Vector3 dg_dp;
    for (int i = 0; i < 3; ++i) {
      dg_dp[i] = 2 * a2[i] * p[i] / (den[i] * den[i]);
      dg_dt -= 2 * a2[i] * p[i] * p[i] / (den[i] * den[i] * den[i]);
    }
    const Vector3 dt_dp = -dg_dp / dg_dt;
    Matrix3 dq_dp = a2.cwiseQuotient(den).asDiagonal();
    for (int i = 0; i < 3; ++i)
      dq_dp.row(i) -= a2[i] * p[i] / (den[i] * den[i]) * dt_dp.transpose();
    const Vector3 q = a2.cwiseProduct(p).cwiseQuotient(den);
    const Vector3 grad = q.cwiseQuotient(a2);
    const Vector3 n = grad.normalized();
    const Matrix3 dn_dq =
        (Matrix3::Identity() - n * n.transpose()) * a2.cwiseInverse().asDiagonal() / grad.norm();
    return dn_dq * dq_dp;
  }
  double boundingRadius() const override { return a_.maxCoeff(); }
  Vector3 halfExtents() const override { return a_; }

 private:
  double projectionRoot(const Vector3& p) const {
    const Vector3 a2 = a_.cwiseProduct(a_);
    auto f = [&](double t) {
      double s = 0.0;
      for (int i = 0; i < 3; ++i) s += std::pow(a_[i] * p[i] / (a2[i] + t), 2);
      return s - 1.0;
    };
    double lo = -a2.minCoeff() + 1e-18 * a2.minCoeff(),
           hi = std::max(0.0, p.norm() * a_.maxCoeff());
    while (f(hi) > 0) hi = 2 * hi + a2.maxCoeff();
    for (int it = 0; it < 200 && hi - lo > 1e-16 * (1 + std::abs(hi)); ++it) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  Vector3 a_;
};

}  // namespace

std::unique_ptr<ObjectShape> makeSphere(double radius) {
  requirePositive(radius, "the sphere's radius");
  return std::make_unique<Sphere>(radius);
}

std::unique_ptr<ObjectShape> makeCylinder(double radius, double height) {
  requirePositive(radius, "the cylinder's radius");
  requirePositive(height, "the cylinder's height");
  return std::make_unique<Cylinder>(radius, height);
}

std::unique_ptr<ObjectShape> makeBox(const Vector3& half_extents) {
  for (int i = 0; i < 3; ++i) requirePositive(half_extents[i], "every half extent of the box");
  return std::make_unique<Box>(half_extents);
}

std::unique_ptr<ObjectShape> makeEllipsoid(const Vector3& semi_axes) {
  for (int i = 0; i < 3; ++i) requirePositive(semi_axes[i], "every semi-axis of the ellipsoid");
  return std::make_unique<Ellipsoid>(semi_axes);
}

Vector3 signedDistanceGradient(const ObjectShape& shape, const Vector3& p) {
  const double d = shape.signedDistance(p);
  if (std::abs(d) > 1e-12) return (p - shape.project(p)) / d;
  return shape.outwardNormal(p);
}

Vector3 centerOfMassHalfWidths(const ObjectShape& shape, double uncertainty) {
  if (!(uncertainty >= 0.0) || !std::isfinite(uncertainty))
    throw InvalidInput("center_of_mass_uncertainty", "must be finite and ≥ 0 (m)");
  return shape.halfExtents().cwiseMin(uncertainty);
}

SurfaceGraph discretizeSurface(const ObjectShape& shape, int nu, int nv) {
  if (nu < 3 || nv < 2) throw InvalidInput("resolution", "needs at least 3 × 2 samples");
  SurfaceGraph g;
  g.points.resize(3, nu * nv);
  g.normals.resize(3, nu * nv);
  g.neighbours.assign(static_cast<std::size_t>(nu) * nv, {});
  auto index = [nu](int i, int j) { return j * nu + i; };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const Vector3 p = shape.surfacePoint((i + 0.5) / nu, (j + 0.5) / nv);
      g.points.col(index(i, j)) = p;
      g.normals.col(index(i, j)) = -shape.outwardNormal(p);
    }
  }
  auto link = [&](int a, int b) {
    g.neighbours[a].push_back(b);
    g.neighbours[b].push_back(a);
  };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      if (i + 1 < nu)
        link(index(i, j), index(i + 1, j));
      else if (shape.periodicU() && nu > 2)
        link(index(i, j), index(0, j));
      if (j + 1 < nv) link(index(i, j), index(i, j + 1));
    }
  }
  return g;
}

}  // namespace graspd::planner
