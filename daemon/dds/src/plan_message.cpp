// PlannedGrasp ↔ GraspPlan; see plan_message.hpp.
#include "dds/plan_message.hpp"

#include <cmath>

#include "dds/vector_message.hpp"
#include "planner/fingertip_contact.hpp"
#include "planner_online/hand_posture.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::dds {

namespace {

using online::InvalidInput;
constexpr double kTipTolerance = 2e-3;  // m: a supplied contact this far from its fingertip is refused

Eigen::Vector3d eigen(const graspd::Vector3& v, const std::string& field) {
  const Eigen::Vector3d e(v.x(), v.y(), v.z());
  if (!e.allFinite()) throw InvalidInput(field, "expected finite numbers");
  return e;
}

graspd::Pose3 pose(const Eigen::Isometry3d& t) {
  graspd::Pose3 p;
  p.position(vectorMessage(t.translation()));
  const Eigen::Quaterniond q(t.linear());
  p.orientation().w(q.w());
  p.orientation().x(q.x());
  p.orientation().y(q.y());
  p.orientation().z(q.z());
  return p;
}

}  // namespace

Eigen::Isometry3d isometry(const graspd::Pose3& p, const std::string& field) {
  const graspd::Quaternion& o = p.orientation();
  const Eigen::Quaterniond q(o.w(), o.x(), o.y(), o.z());
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-6)
    throw InvalidInput(field + ".orientation", "expected a unit quaternion (w, x, y, z)");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.toRotationMatrix();
  t.translation() = eigen(p.position(), field + ".position");
  return t;
}

namespace {

Eigen::VectorXd jointAngles(const graspd::GraspPlan& plan, const online::HandModel& hand) {
  const std::vector<double>& q = plan.joint_angles();
  if (static_cast<int>(q.size()) != hand.jointCount())
    throw InvalidInput("options.plan.joint_angles", "expected " + std::to_string(hand.jointCount()) +
                                                        " angles (the hand's joints), got " + std::to_string(q.size()));
  Eigen::VectorXd v(hand.jointCount());
  for (int f = 0; f < hand.fingerCount(); ++f)
    for (int k = 0; k < hand.lower[static_cast<std::size_t>(f)].size(); ++k) {
      const int j = hand.jointOffset(f) + k;
      const std::string field = "options.plan.joint_angles[" + std::to_string(j) + "]";
      v[j] = q[static_cast<std::size_t>(j)];
      if (!std::isfinite(v[j])) throw InvalidInput(field, "expected a finite angle (rad)");
      if (v[j] < hand.lower[static_cast<std::size_t>(f)][k] || v[j] > hand.upper[static_cast<std::size_t>(f)][k])
        throw InvalidInput(field, "outside the joint's limits");
    }
  return v;
}

}  // namespace

graspd::GraspPlan planMessage(const std::string& goal_id, const worker::PlanAnswer& answer, const online::HandModel& hand) {
  graspd::GraspPlan m;
  m.goal_id(goal_id);
  const config::PlannedGrasp& p = answer.plan;
  m.feasible(answer.error.empty() && p.result.feasible);
  m.failure(answer.error.empty() ? p.result.failure : "the planner failed: " + answer.error);
  if (!answer.error.empty()) return m;
  const planner::StageResult& final = p.result.final();
  m.joint_angles(std::vector<double>(final.posture.data(), final.posture.data() + hand.jointCount()));
  m.wrist_pose(pose(p.wrist_in_world));
  for (int f = 0; f < static_cast<int>(p.contacts.cols()); ++f) {
    graspd::PlannedContact c;
    c.finger(hand.finger_names[static_cast<std::size_t>(f)]);
    c.position(vectorMessage(p.contacts.col(f)));
    c.normal(vectorMessage(p.normals.col(f)));
    if (static_cast<std::size_t>(f) < p.deviated.size())
      for (int s = 0; s < p.deviated[static_cast<std::size_t>(f)].cols(); ++s)
        c.deviated().push_back(vectorMessage(p.deviated[static_cast<std::size_t>(f)].col(s)));
    m.contacts().push_back(c);
  }
  m.contact_radius(p.contact_radius);
  m.q_distance(final.q_distance);
  m.margin(final.d_prime);
  m.compatibility(final.compatibility);
  m.stage1_time(p.result.stage1.seconds);
  m.stage2_time(p.result.stage2 ? p.result.stage2->seconds : 0.0);
  return m;
}

namespace {

// The PlannedGrasp of a message with sized, finite joint angles and wrist; the posture v of
// hand_posture.hpp is the joints, then {H} in {O}.
config::PlannedGrasp fill(const graspd::GraspPlan& m, const online::HandModel& hand, const Eigen::VectorXd& q,
                          const Eigen::Isometry3d& wrist, const Eigen::Isometry3d& object_in_world) {
  config::PlannedGrasp p;
  p.wrist_in_world = wrist;
  const Eigen::Isometry3d hand_in_object = object_in_world.inverse() * wrist;
  Eigen::VectorXd v(hand.jointCount() + 6);
  v << q, hand_in_object.translation(), online::rotationVectorFrom(hand_in_object.linear());
  p.contacts.setZero(3, hand.fingerCount());
  p.normals.setZero(3, hand.fingerCount());
  for (int f = 0; f < hand.fingerCount() && f < static_cast<int>(m.contacts().size()); ++f) {
    const graspd::PlannedContact& c = m.contacts()[static_cast<std::size_t>(f)];
    p.contacts.col(f) = Eigen::Vector3d(c.position().x(), c.position().y(), c.position().z());
    p.normals.col(f) = Eigen::Vector3d(c.normal().x(), c.normal().y(), c.normal().z());
    planner::Matrix3X deviated(3, static_cast<Eigen::Index>(c.deviated().size()));
    for (std::size_t s = 0; s < c.deviated().size(); ++s)
      deviated.col(static_cast<Eigen::Index>(s)) =
          Eigen::Vector3d(c.deviated()[s].x(), c.deviated()[s].y(), c.deviated()[s].z());
    p.deviated.push_back(deviated);
  }
  p.result.feasible = p.result.robust = m.feasible();
  p.result.failure = m.failure();
  p.result.stage1.posture = v;
  p.result.stage1.q_distance = m.q_distance();
  p.result.stage1.force_closed = m.q_distance() < 0.0;
  p.result.stage1.d_prime = m.margin();
  p.result.stage1.compatibility = m.compatibility();
  p.contact_radius = m.contact_radius();
  p.seconds = m.stage1_time() + m.stage2_time();
  return p;
}

}  // namespace

std::optional<config::PlannedGrasp> plannedGraspForDisplay(const graspd::GraspPlan& m, const online::HandModel& hand,
                                                           const Eigen::Isometry3d& object_in_world) {
  if (static_cast<int>(m.joint_angles().size()) != hand.jointCount()) return std::nullopt;
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(m.joint_angles().data(), hand.jointCount());
  const graspd::Pose3& w = m.wrist_pose();
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
  wrist.linear() = Eigen::Quaterniond(w.orientation().w(), w.orientation().x(), w.orientation().y(), w.orientation().z())
                       .normalized()
                       .toRotationMatrix();
  wrist.translation() = Eigen::Vector3d(w.position().x(), w.position().y(), w.position().z());
  return fill(m, hand, q, wrist, object_in_world);
}

std::shared_ptr<const config::PlannedGrasp> plannedGrasp(const graspd::GraspPlan& m, const online::HandModel& hand,
                                                         const Eigen::Isometry3d& object_in_world) {
  if (!m.feasible()) throw InvalidInput("options.plan.feasible", "a supplied plan must be feasible");
  const Eigen::VectorXd q = jointAngles(m, hand);
  const Eigen::Isometry3d wrist = isometry(m.wrist_pose(), "options.plan.wrist_pose");
  if (static_cast<int>(m.contacts().size()) != hand.fingerCount())
    throw InvalidInput("options.plan.contacts", "expected one contact per finger (" +
                                                    std::to_string(hand.fingerCount()) + ")");
  planner::requireContactRadius(m.contact_radius(), "options.plan.contact_radius");
  auto p = std::make_shared<config::PlannedGrasp>(fill(m, hand, q, wrist, object_in_world));
  online::HandPosture posture(hand);
  posture.update(p->result.stage1.posture);
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const graspd::PlannedContact& c = m.contacts()[static_cast<std::size_t>(f)];
    const std::string field = "options.plan.contacts[" + std::to_string(f) + "]";
    if (c.finger() != hand.finger_names[static_cast<std::size_t>(f)])
      throw InvalidInput(field + ".finger", "expected \"" + hand.finger_names[static_cast<std::size_t>(f)] +
                                                "\" (the hand's finger order)");
    (void)eigen(c.position(), field + ".position");
    const Eigen::Vector3d n = eigen(c.normal(), field + ".normal");
    if (std::abs(n.norm() - 1.0) > 1e-6) throw InvalidInput(field + ".normal", "expected a unit vector");
    for (const graspd::Vector3& d : c.deviated()) (void)eigen(d, field + ".deviated");
    // On its fingertip: the tip, or where the contact sphere meets a surface with this normal.
    const double radius = planner::fingertipRadius(hand.fingers[static_cast<std::size_t>(f)], m.contact_radius());
    const Eigen::Vector3d expected = object_in_world * planner::contactSphereCentre(posture, f, radius) + radius * n;
    const double off = (expected - p->contacts.col(f)).norm();
    if (off > kTipTolerance)
      throw InvalidInput(field + ".position", "is " + std::to_string(off * 1e3) + " mm from the fingertip" +
                                                  (radius > 0.0 ? "'s contact sphere" : std::string()) +
                                                  " at the plan's joint angles and wrist pose");
  }
  return p;
}

}  // namespace graspd::dds
