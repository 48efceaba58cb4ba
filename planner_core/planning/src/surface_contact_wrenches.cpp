// Surface-contact primitive wrenches and their position derivatives; see
// surface_contact_wrenches.hpp.
#include "planner/surface_contact_wrenches.hpp"

#include <cmath>
#include <numbers>

#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

namespace {

// ∂t/∂n and ∂o/∂n of ContactFrame::fromNormal (same choice of the projected axis).
void frameDerivatives(const ContactFrame& frame, Matrix3& dt_dn, Matrix3& do_dn) {
  const Vector3& n = frame.normal;
  const Vector3 axis = std::abs(n.x()) < std::sqrt(0.5) ? Vector3::UnitX() : Vector3::UnitY();
  const Vector3 u = axis - axis.dot(n) * n;
  const Matrix3 du_dn = -(n * axis.transpose() + axis.dot(n) * Matrix3::Identity());
  const Vector3& t = frame.tangent;
  dt_dn = (Matrix3::Identity() - t * t.transpose()) / u.norm() * du_dn;
  do_dn = crossMatrix(n) * dt_dn - crossMatrix(t);
}

}  // namespace

SurfaceContactWrenches surfaceContactWrenches(const ObjectShape& shape, const Matrix3X& positions,
                                              const WrenchSpaceOptions& options) {
  if (options.model != ContactModel::HardFinger)
    throw InvalidInput("contact_model", "the planner models hard-finger contacts only");
  if (!options.torque_scale) throw InvalidInput("torque_scale", "must be set for the planner");
  SurfaceContactWrenches out;
  const int n = static_cast<int>(positions.cols());
  for (int i = 0; i < n; ++i)
    out.contacts.push_back({positions.col(i), -shape.outwardNormal(positions.col(i))});
  out.wrenches = buildPrimitiveWrenches(out.contacts, options);

  const double mu = options.friction, rho = *options.torque_scale;
  const double scale =
      options.normalization == EdgeNormalization::UnitNormal ? 1.0 : 1.0 / std::sqrt(1.0 + mu * mu);
  const int edges = options.cone_edges;
  out.jacobians.resize(static_cast<std::size_t>(n) * edges);
  for (int i = 0; i < n; ++i) {
    const Vector3 p = positions.col(i);
    const Matrix3 dn_dp = -shape.outwardNormalJacobian(p);
    const ContactFrame frame = ContactFrame::fromNormal(out.contacts[i].normal);
    Matrix3 dt_dn, do_dn;
    frameDerivatives(frame, dt_dn, do_dn);
    const Matrix3 arm = crossMatrix(p - options.center);
    for (int j = 0; j < edges; ++j) {
      const int col = i * edges + j;
      const double theta = 2.0 * std::numbers::pi * j / edges;
      const Matrix3 ds_dn =
          scale * (Matrix3::Identity() + mu * (std::cos(theta) * dt_dn + std::sin(theta) * do_dn));
      const Matrix3 ds_dp = ds_dn * dn_dp;
      const Vector3 s = out.wrenches.forces.col(col);
      Eigen::Matrix<double, 6, 3>& jac = out.jacobians[col];
      jac.topRows<3>() = ds_dp;
      jac.bottomRows<3>() = (arm * ds_dp - crossMatrix(s)) / rho;
    }
  }
  return out;
}

Matrix3X contactPositionGradient(const SurfaceContactWrenches& w, const Matrix6X& wrench_gradient) {
  Matrix3X grad = Matrix3X::Zero(3, w.wrenches.contact_count);
  for (int j = 0; j < w.wrenches.size(); ++j)
    grad.col(w.wrenches.contact_of[j]) += w.jacobians[j].transpose() * wrench_gradient.col(j);
  return grad;
}

}  // namespace graspd::planner
