// The fingertip's contact sphere; see fingertip_contact.hpp.
#include "planner/fingertip_contact.hpp"

namespace graspd::planner {

namespace {

int distalRow(const HandPosture& posture, int finger) {
  return static_cast<int>(posture.hand().fingers[static_cast<std::size_t>(finger)].rows.size()) - 1;
}

}  // namespace

Matrix3 sphereNormalJacobian(const ObjectShape& shape, const Vector3& centre) {
  constexpr double kStep = 1e-7;  // m: ≪ any radius of curvature, ≫ the gradient's rounding (1e-16 m / d)
  Matrix3 d;
  for (int k = 0; k < 3; ++k) {
    const Vector3 e = kStep * Vector3::Unit(k);
    d.col(k) = (signedDistanceGradient(shape, centre + e) - signedDistanceGradient(shape, centre - e)) / (2 * kStep);
  }
  return d;
}

double fingertipRadius(const HandPosture& posture, int finger, double radius) {
  return posture.hand().fingers[static_cast<std::size_t>(finger)].pad_normal.isZero() ? 0.0 : radius;
}

Vector3 contactSphereCentre(const HandPosture& posture, int finger, double radius) {
  if (radius == 0.0) return posture.tip(finger);
  const online::FingerModel& model = posture.hand().fingers[static_cast<std::size_t>(finger)];
  return posture.linkPoint(finger, distalRow(posture, finger), model.tip - radius * model.pad_normal);
}

FingertipContact fingertipContact(const HandPosture& posture, const ObjectShape& shape, int finger,
                                  double radius, bool jacobians) {
  FingertipContact c;
  c.radius = fingertipRadius(posture, finger, radius);
  c.tip = posture.tip(finger);
  if (jacobians) c.tip_jacobian = posture.tipJacobian(finger);
  if (c.radius == 0.0) {  // the seed's point: the same numbers as before the sphere existed
    c.centre = c.point = c.tip;
    c.normal = shape.outwardNormal(c.tip);
    if (jacobians) c.centre_jacobian = c.point_jacobian = c.tip_jacobian;
    return c;
  }
  const online::FingerModel& model = posture.hand().fingers[static_cast<std::size_t>(finger)];
  const Vector3 local = model.tip - c.radius * model.pad_normal;
  const int row = distalRow(posture, finger);
  c.centre = posture.linkPoint(finger, row, local);
  c.normal = signedDistanceGradient(shape, c.centre);
  c.point = c.centre - c.radius * c.normal;
  if (jacobians) {
    c.centre_jacobian = posture.linkPointJacobian(finger, row, local);
    c.point_jacobian = c.centre_jacobian - c.radius * sphereNormalJacobian(shape, c.centre) * c.centre_jacobian;
  }
  return c;
}

Eigen::Matrix3Xd contactFingerJacobian(const HandPosture& posture, const FingertipContact& contact, int finger) {
  if (contact.radius == 0.0) return posture.fingerJacobianInObject(finger);
  const online::HandModel& hand = posture.hand();
  return posture.linkPointJacobianAt(finger, distalRow(posture, finger), contact.point)
      .middleCols(hand.jointOffset(finger), hand.fingers[static_cast<std::size_t>(finger)].actuated_count);
}

}  // namespace graspd::planner
