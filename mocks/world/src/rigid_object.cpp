// RigidObject: penalty contacts and semi-implicit Euler (see the header).
#include "mocks/rigid_object.hpp"

#include <algorithm>
#include <cmath>

namespace graspd::mocks {
namespace {

// The solid's inertia about its centre from the bounding radius of its shape: a solid sphere of
// that radius. A rough but positive-definite guess: the mock needs a plausible rotational
// response, not the exact tensor of each shape.
Eigen::Matrix3d roughInertia(const planner::ObjectShape& shape, double mass) {
  const double r = shape.boundingRadius();
  return Eigen::Matrix3d::Identity() * (0.4 * mass * r * r * 0.5);
}

}  // namespace

RigidObject::RigidObject(std::shared_ptr<const planner::ObjectShape> shape, const Eigen::Isometry3d& pose,
                         RigidObjectSettings settings)
    : shape_(std::move(shape)), pose_(pose), settings_(settings), inertia_body_(roughInertia(*shape_, settings.mass)) {
  constexpr int kU = 24, kV = 12;
  for (int i = 0; i < kU; ++i)
    for (int j = 0; j <= kV; ++j) support_points_.push_back(shape_->surfacePoint((i + 0.5) / kU, static_cast<double>(j) / kV));
}

void RigidObject::contactForce(const ContactProbe& probe, ContactState& c) const {
  const Vector3 centre_o = pose_.inverse() * probe.centre;
  const double sd = shape_->signedDistance(centre_o);
  const double penetration = probe.radius - sd;
  if (penetration <= 0.0) {
    c = ContactState{};
    return;
  }
  const Vector3 surface_o = shape_->project(centre_o);
  const Vector3 normal_o = shape_->outwardNormal(centre_o);
  const Vector3 point = pose_ * surface_o;
  const Vector3 normal = pose_.linear() * normal_o;
  if (!c.touching) c.anchor_in_object = surface_o;
  // Velocity of the probe relative to the object's material point under it.
  const Vector3 object_point_velocity = velocity_ + angular_velocity_.cross(point - pose_.translation());
  const Vector3 relative = probe.velocity - object_point_velocity;
  const double approach = -relative.dot(normal);  // > 0 while pressing in
  const auto& law = settings_.law;
  const double fn = std::max(0.0, law.normal_stiffness * penetration + law.normal_damping * approach);
  // Tangential: spring to the anchor, in the tangent plane.
  Vector3 displacement = point - pose_ * c.anchor_in_object;
  displacement -= displacement.dot(normal) * normal;
  Vector3 v_t = relative - relative.dot(normal) * normal;
  // Force on the probe opposes its motion relative to the anchor; the object gets the opposite.
  Vector3 ft_on_probe = -law.tangential_stiffness * displacement - law.tangential_damping * v_t;
  const double cap = settings_.friction * fn;
  c.sliding = false;
  if (ft_on_probe.norm() > cap) {
    c.sliding = true;
    ft_on_probe = ft_on_probe.normalized() * cap;
    // The anchor follows so that the spring holds exactly the cap.
    c.anchor_in_object = pose_.inverse() * (point + ft_on_probe / law.tangential_stiffness);
  }
  c.touching = true;
  c.penetration = penetration;
  c.normal_force = fn;
  c.point = point;
  c.normal = normal;
  // The probe pushes the object inwards (−normal) and drags it with −ft_on_probe.
  c.force_on_object = -fn * normal - ft_on_probe;
}

// The table's friction is regularised Coulomb (no anchors for its many sample points): viscous up
// to the cap, N·s/m per sample point.
constexpr double kTableViscosity = 20.0;

void RigidObject::tableForces(Vector3& force, Vector3& torque) const {
  if (!settings_.table_height) return;
  const auto& law = settings_.law;
  for (const Vector3& local : support_points_) {
    const Vector3 p = pose_ * local;
    const double depth = *settings_.table_height - p.z();
    if (depth <= 0.0) continue;
    const Vector3 v = velocity_ + angular_velocity_.cross(p - pose_.translation());
    const double fn = std::max(0.0, law.normal_stiffness * depth - law.normal_damping * v.z());
    Vector3 v_t(v.x(), v.y(), 0.0);
    // Regularised Coulomb on the table (no anchors for the many sample points).
    Vector3 ft = -kTableViscosity * v_t;
    if (ft.norm() > settings_.friction * fn) ft = ft.normalized() * settings_.friction * fn;
    const Vector3 f = Vector3(0, 0, fn) + ft;
    force += f;
    torque += (p - pose_.translation()).cross(f);
  }
}

Vector3 RigidObject::rollingResistance(double table_normal, const Eigen::Matrix3d& inertia_world, double dt) const {
  const Vector3 roll(angular_velocity_.x(), angular_velocity_.y(), 0.0);  // about horizontal axes
  if (table_normal <= 0.0 || roll.norm() == 0.0 || !settings_.table_height) return Vector3::Zero();
  const double lever = std::max(0.0, pose_.translation().z() - *settings_.table_height);
  // Never more than stops the roll within this step: resistance slows, it does not turn back.
  const double stopping = (inertia_world * roll).norm() / dt;
  return -std::min(settings_.rolling_resistance * table_normal * lever, stopping) * roll.normalized();
}

void RigidObject::step(double dt, const std::vector<ContactProbe>& probes, std::vector<ContactState>& contacts,
                       const Vector3& external_force, const Vector3& external_torque) {
  contacts.resize(probes.size());
  Vector3 force = Vector3(0, 0, -settings_.mass * settings_.gravity) + external_force;
  Vector3 torque = external_torque;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    contactForce(probes[i], contacts[i]);
    if (!contacts[i].touching) continue;
    force += contacts[i].force_on_object;
    torque += (contacts[i].point - pose_.translation()).cross(contacts[i].force_on_object);
  }
  Vector3 table_force = Vector3::Zero(), table_torque = Vector3::Zero();
  tableForces(table_force, table_torque);
  if (fixed_) return;
  // Static friction on the table: the regularised law above creeps under any push, so an object
  // at rest stays at rest while the rest of the tangential force is within μ·N and the rest of
  // the torque within μ·N times its bounding radius (the table's rolling resistance, ASSUMED).
  const double table_normal = table_force.z();
  const Vector3 push(force.x(), force.y(), 0.0);
  const bool resting = velocity_.norm() < settings_.rest_speed && angular_velocity_.norm() * shape_->boundingRadius() < settings_.rest_speed;
  const bool pressed_down = force.z() + table_normal <= 0.1 * settings_.mass * settings_.gravity;  // not lifting off
  if (table_normal > 0.0 && resting && pressed_down && push.norm() <= settings_.friction * table_normal &&
      torque.norm() <= settings_.friction * table_normal * shape_->boundingRadius()) {
    velocity_.setZero();
    angular_velocity_.setZero();
    return;
  }
  force += table_force;
  torque += table_torque;
  const Eigen::Matrix3d rotation = pose_.linear();
  const Eigen::Matrix3d inertia_world = rotation * inertia_body_ * rotation.transpose();
  torque += rollingResistance(table_normal, inertia_world, dt);
  velocity_ += dt * force / settings_.mass;
  angular_velocity_ += dt * inertia_world.inverse() * (torque - angular_velocity_.cross(inertia_world * angular_velocity_));
  pose_.translation() += dt * velocity_;
  const double angle = angular_velocity_.norm() * dt;
  if (angle > 0.0) {
    const Eigen::AngleAxisd turn(angle, angular_velocity_.normalized());
    Eigen::Quaterniond q(turn * Eigen::Quaterniond(rotation));
    pose_.linear() = q.normalized().toRotationMatrix();
  }
}

}  // namespace graspd::mocks
