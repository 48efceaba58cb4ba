// Grasp quality measures.
#include "planner/quality_measures.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "planner/glpk_lp.hpp"
#include "planner_online/grasp_properties.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

double smallestSingularValue(const Eigen::MatrixXd& g) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(g);
  const auto& s = svd.singularValues();
  // G is 6 × l with l ≥ 6 for force-closable grasps; fewer columns leave σ_min = 0.
  return g.cols() < g.rows() ? 0.0 : s[s.size() - 1];
}

ManipulabilityEllipsoid manipulabilityEllipsoid(const Eigen::MatrixXd& g,
                                                const Eigen::MatrixXd& j) {
  const Eigen::MatrixXd gt_pinv = g.transpose().completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd h = gt_pinv * j;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(h);
  const auto& s = svd.singularValues();
  ManipulabilityEllipsoid out;
  if (s.size() == 0 || s[0] == 0.0) return out;
  out.measure = 1.0;
  for (int i = 0; i < s.size() && s[i] > kRankTolerance * s[0]; ++i) {
    out.measure *= s[i];
    ++out.rank;
  }
  const double r = out.rank;
  out.volume = std::pow(std::numbers::pi, r / 2.0) / std::tgamma(r / 2.0 + 1.0) * out.measure;
  return out;
}

double centroidToCenterOfMass(const std::vector<Contact>& contacts, const Vector3& center_of_mass) {
  if (contacts.empty()) throw InvalidInput("contacts", "needs at least one contact");
  Vector3 centroid = Vector3::Zero();
  for (const Contact& c : contacts) centroid += c.position;
  centroid /= static_cast<double>(contacts.size());
  return (center_of_mass - centroid).norm();
}

std::optional<double> minimumNormalForceSum(const PrimitiveWrenches& w, const Vector6& external) {
  const int n = w.size();
  GeneralLp lp = GeneralLp::zeros(6, n);
  lp.a = w.wrenches;
  Vector6 target = -external;
  target.tail<3>() /= w.torque_scale;
  lp.row_lower = target;
  lp.row_upper = target;
  for (int j = 0; j < n; ++j) lp.cost[j] = w.normal_force[j];
  const GeneralLpSolution sol = solveWithGlpk(lp);
  if (sol.status != GeneralLpSolution::Status::Optimal) return std::nullopt;
  return sol.objective;
}

double forceTransmissionRatio(const Eigen::MatrixXd& finger_jacobian, const Vector3& direction) {
  const double q = direction.dot(finger_jacobian * finger_jacobian.transpose() * direction);
  return 1.0 / std::sqrt(q);
}

CompatibilityIndex compatibilityIndex(const std::vector<Eigen::MatrixXd>& finger_jacobians,
                                      const std::vector<Matrix3X>& directions,
                                      const std::vector<double>& weights) {
  if (directions.size() != finger_jacobians.size()) {
    throw InvalidInput("directions", "needs one set of directions per finger Jacobian");
  }
  if (!weights.empty() && weights.size() != finger_jacobians.size()) {
    throw InvalidInput("weights", "needs one weight per finger (or none)");
  }
  CompatibilityIndex out;
  for (std::size_t i = 0; i < finger_jacobians.size(); ++i) {
    if (finger_jacobians[i].rows() != 3) {
      throw InvalidInput("finger_jacobians[" + std::to_string(i) + "]",
                         "must have 3 rows (contact-point velocity)");
    }
    const Eigen::Matrix3d jjt = finger_jacobians[i] * finger_jacobians[i].transpose();
    double ci = 0.0;
    for (int k = 0; k < directions[i].cols(); ++k) {
      const Vector3 u = directions[i].col(k).normalized();
      ci += 1.0 / u.dot(jjt * u);  // r_k²
    }
    out.per_finger.push_back(ci);
    out.total += (weights.empty() ? 1.0 : weights[i]) * ci;
  }
  return out;
}

}  // namespace graspd::planner
