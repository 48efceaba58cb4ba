// Deepest points of segments and plates in a convex object; see solid_clearance.hpp.
#include "planner/solid_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace graspd::planner {

namespace {

// Iteration limits: a scan of 8 intervals brackets the minimum, golden section shrinks the
// bracket by 0.618 a step (40 steps: 1e-9 of the bracket, < 1e-11 m on a hand's links);
// projected gradient starts from the best of a 4 × 4 scan of each fan triangle and stops once
// its step is below 1e-11 m (at most 80 steps); inside
// the object nested golden sections take over (40 × 40 steps: 1e-8 of the plate).
constexpr int kScanSteps = 8;
constexpr int kGoldenSteps = 40;
constexpr int kTriangleScan = 4;
constexpr int kNestedSteps = 40;  // per level of the nested golden sections (inside only)
constexpr int kGradientSteps = 80;
constexpr double kSmallestStep = 1e-11;  // m

struct PlaneFrame {
  Vector3 origin, u, w;  // orthonormal in-plane axes
  Eigen::Vector2d to2d(const Vector3& p) const {
    return {(p - origin).dot(u), (p - origin).dot(w)};
  }
  Vector3 to3d(const Eigen::Vector2d& x) const { return origin + x[0] * u + x[1] * w; }
};

PlaneFrame planeOf(std::span<const Vector3> corners) {
  PlaneFrame f;
  f.origin = corners[0];
  f.u = (corners[1] - corners[0]).normalized();
  Vector3 normal = Vector3::Zero();
  for (std::size_t k = 1; k + 1 < corners.size(); ++k)
    normal += (corners[k] - corners[0]).cross(corners[k + 1] - corners[0]);
  f.w = normal.normalized().cross(f.u);
  return f;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a[0] * b[1] - a[1] * b[0];
}

// Closest point of the convex polygon (counter-clockwise in 2-D) to x.
Eigen::Vector2d projectOntoPolygon(const std::vector<Eigen::Vector2d>& poly,
                                   const Eigen::Vector2d& x) {
  const std::size_t n = poly.size();
  bool inside = true;
  for (std::size_t k = 0; k < n && inside; ++k)
    inside = cross2(poly[(k + 1) % n] - poly[k], x - poly[k]) >= 0.0;
  if (inside) return x;
  Eigen::Vector2d best = poly[0];
  double best_d = HUGE_VAL;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d a = poly[k], e = poly[(k + 1) % n] - a;
    const double t = std::clamp((x - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d c = a + t * e;
    if ((c - x).squaredNorm() < best_d) {
      best_d = (c - x).squaredNorm();
      best = c;
    }
  }
  return best;
}

// Golden-section search for the minimum of a unimodal f on [lo, hi]: the argument.
template <class F>
double goldenMinimum(F&& f, double lo, double hi, int steps) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < steps; ++it) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - ratio * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + ratio * (hi - lo);
      f2 = f(x2);
    }
  }
  return 0.5 * (x1 + x2);
}

// The chord of the convex polygon at abscissa u: its lowest and highest ordinate.
std::pair<double, double> chordAt(const std::vector<Eigen::Vector2d>& poly, double u) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d a = poly[k], b = poly[(k + 1) % poly.size()];
    if ((u < std::min(a[0], b[0])) || (u > std::max(a[0], b[0]))) continue;
    const double y = a[0] == b[0] ? a[1] : a[1] + (b[1] - a[1]) * (u - a[0]) / (b[0] - a[0]);
    const double y2 = a[0] == b[0] ? b[1] : y;
    lo = std::min({lo, y, y2});
    hi = std::max({hi, y, y2});
  }
  return {lo, hi};
}

// Where sd is not smooth (inside the object: the signed distance of a box is a maximum over
// its faces) gradient steps stall on the kinks; a minimum of a convex function over a convex
// polygon is also the minimum over u of the minimum along each chord, both unimodal, so nested
// golden sections find it whatever the kinks.
Eigen::Vector2d nestedGoldenMinimum(const PlaneFrame& frame,
                                    const std::vector<Eigen::Vector2d>& poly,
                                    const ObjectShape& shape) {
  double umin = HUGE_VAL, umax = -HUGE_VAL;
  for (const auto& p : poly) {
    umin = std::min(umin, p[0]);
    umax = std::max(umax, p[0]);
  }
  auto along = [&](double u) {
    const auto [lo, hi] = chordAt(poly, u);
    auto f = [&](double w) { return shape.signedDistance(frame.to3d({u, w})); };
    const double w = goldenMinimum(f, lo, hi, kNestedSteps);
    return std::pair{w, f(w)};
  };
  const double u =
      goldenMinimum([&](double x) { return along(x).second; }, umin, umax, kNestedSteps);
  return {u, along(u).first};
}

}  // namespace

DeepestPoint deepestPointOnSegment(const ObjectShape& shape, const Vector3& a, const Vector3& b) {
  const Vector3 e = b - a;
  auto sd = [&](double t) { return shape.signedDistance(a + t * e); };
  // A coarse scan first: inside the object the models' signed distance need not be convex
  // (an ellipsoid's interior projection picks one of several roots), and golden section on a
  // non-convex function would jump between local minima.
  int best_k = 0;
  double best_f = HUGE_VAL;
  for (int k = 0; k <= kScanSteps; ++k) {
    const double f = sd(static_cast<double>(k) / kScanSteps);
    if (f < best_f) {
      best_f = f;
      best_k = k;
    }
  }
  const double lo = std::max(0, best_k - 1) / static_cast<double>(kScanSteps);
  const double hi = std::min(kScanSteps, best_k + 1) / static_cast<double>(kScanSteps);
  const double t = goldenMinimum(sd, lo, hi, kGoldenSteps);
  DeepestPoint best{a + t * e, sd(t), t};
  // The bracket's ends compete too: a convex function on a segment is often least at one.
  for (const double end : {lo, hi}) {
    const double f = sd(end);
    if (f < best.signed_distance) best = {a + end * e, f, end};
  }
  return best;
}

DeepestPoint deepestPointOnPolygon(const ObjectShape& shape, std::span<const Vector3> corners) {
  const PlaneFrame frame = planeOf(corners);
  std::vector<Eigen::Vector2d> poly;
  for (const Vector3& c : corners) poly.push_back(frame.to2d(c));
  double area = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k)
    area += cross2(poly[k], poly[(k + 1) % poly.size()]);
  if (area < 0.0) std::reverse(poly.begin(), poly.end());

  // Start from the best point of a scan of the polygon's fan triangles (for the same reason
  // as the segment's scan).
  Eigen::Vector2d x = poly[0];
  double fx = HUGE_VAL, diameter = 0.0;
  for (std::size_t t = 1; t + 1 < poly.size(); ++t) {
    for (int i = 0; i <= kTriangleScan; ++i) {
      for (int j = 0; i + j <= kTriangleScan; ++j) {
        const Eigen::Vector2d y =
            poly[0] + (i * (poly[t] - poly[0]) + j * (poly[t + 1] - poly[0])) /
                          static_cast<double>(kTriangleScan);
        const double f = shape.signedDistance(frame.to3d(y));
        if (f < fx) {
          fx = f;
          x = y;
        }
      }
    }
  }
  for (const auto& p : poly) diameter = std::max(diameter, (p - poly[0]).norm());
  double step = 0.5 * diameter / kTriangleScan;
  for (int it = 0; it < kGradientSteps && step > kSmallestStep; ++it) {
    const Vector3 g = signedDistanceGradient(shape, frame.to3d(x));
    const Eigen::Vector2d g2(g.dot(frame.u), g.dot(frame.w));
    if (g2.norm() < 1e-14) break;  // the gradient is normal to the plate: x is the minimum
    const Eigen::Vector2d y = projectOntoPolygon(poly, x - step * g2.normalized());
    const double fy = shape.signedDistance(frame.to3d(y));
    if (fy < fx) {
      x = y;
      fx = fy;
      step *= 1.5;
    } else {
      step *= 0.5;
    }
  }
  if (fx < 0.0) {
    const Eigen::Vector2d y = nestedGoldenMinimum(frame, poly, shape);
    const double fy = shape.signedDistance(frame.to3d(y));
    if (fy < fx) {
      x = y;
      fx = fy;
    }
  }
  return {frame.to3d(x), fx, 0.0};
}

}  // namespace graspd::planner
