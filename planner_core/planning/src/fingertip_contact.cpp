// The fingertip's contact sphere; see fingertip_contact.hpp.
#include "planner/fingertip_contact.hpp"

#include "planner_online/invalid_input.hpp"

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

void requireContactRadius(double radius, const std::string& field) {
  if (!(radius >= 0.0 && radius <= kMaxContactRadius))
    throw online::InvalidInput(field, "must be ≥ 0 and ≤ " + std::to_string(kMaxContactRadius) + " (m)");
}

double fingertipRadius(const online::FingerModel& finger, double radius) {
  return finger.pad_normal.isZero() ? 0.0 : radius;
}

Vector3 sphereCentreInDistal(const online::FingerModel& finger, double radius) {
  return finger.tip - radius * finger.pad_normal;
}

Vector3 contactSphereCentre(const HandPosture& posture, int finger, double radius) {
  if (radius == 0.0) return posture.tip(finger);
  const online::FingerModel& model = posture.hand().fingers[static_cast<std::size_t>(finger)];
  return posture.linkPoint(finger, distalRow(posture, finger), sphereCentreInDistal(model, radius));
}

FingertipContact fingertipContact(const HandPosture& posture, const ObjectShape& shape, int finger,
                                  double radius, bool jacobians) {
  FingertipContact c;
  const online::FingerModel& model = posture.hand().fingers[static_cast<std::size_t>(finger)];
  c.radius = fingertipRadius(model, radius);
  c.tip = posture.tip(finger);
  if (jacobians) c.tip_jacobian = posture.tipJacobian(finger);
  if (c.radius == 0.0) {  // the seed's point: the same numbers as before the sphere existed
    c.centre = c.point = c.tip;
    c.normal = shape.outwardNormal(c.tip);
    if (jacobians) c.centre_jacobian = c.point_jacobian = c.tip_jacobian;
    return c;
  }
  const Vector3 local = sphereCentreInDistal(model, c.radius);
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
