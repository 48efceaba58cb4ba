// Reads a stored reference plan; see reference_plan.hpp.
#include "support/reference_plan.hpp"

#include <numbers>
#include <stdexcept>

#include "config/document_file.hpp"
#include "planner_online/hand_posture.hpp"

namespace graspd::testing {

namespace {

Eigen::Vector3d vector3(const config::Json& j) { return Eigen::Vector3d(j.at(0), j.at(1), j.at(2)); }

}  // namespace

std::shared_ptr<const config::PlannedGrasp> readReferencePlan(const std::string& scenario, const config::PlanRequest& request) {
  const config::Json doc = config::readDocumentFile(std::string(GRASPD_SOURCE_DIR) + "/tests/planner/reference_plans/" +
                                                    scenario + ".plan.json");
  const online::HandModel& hand = request.hand.model;
  auto plan = std::make_shared<config::PlannedGrasp>();
  const config::Json& w = doc.at("wrist_pose");
  const config::Json& o = w.at("orientation");  // w, x, y, z
  plan->wrist_in_world.linear() = Eigen::Quaterniond(o.at(0), o.at(1), o.at(2), o.at(3)).normalized().toRotationMatrix();
  plan->wrist_in_world.translation() = vector3(w.at("position"));
  // The posture vector of hand_posture.hpp: the joints, then {H} in {O}.
  const Eigen::Isometry3d hand_in_object = request.object.pose.inverse() * plan->wrist_in_world;
  Eigen::VectorXd v(hand.jointCount() + 6);
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const config::Json& angles = doc.at("joint_angles_deg").at(hand.finger_names[static_cast<std::size_t>(f)]);
    for (int k = 0; k < hand.fingers[static_cast<std::size_t>(f)].actuated_count; ++k)
      v[hand.jointOffset(f) + k] = angles.at(request.hand.joints[static_cast<std::size_t>(k)].name).get<double>() * std::numbers::pi / 180.0;
  }
  v.segment<3>(hand.jointCount()) = hand_in_object.translation();
  v.tail<3>() = online::rotationVectorFrom(hand_in_object.linear());
  const config::Json& contacts = doc.at("contacts");
  if (static_cast<int>(contacts.size()) != hand.fingerCount()) throw std::runtime_error(scenario + ": one contact per finger expected");
  plan->contacts.resize(3, hand.fingerCount());
  plan->normals.resize(3, hand.fingerCount());
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const config::Json& c = contacts.at(static_cast<std::size_t>(f));
    plan->contacts.col(f) = vector3(c.at("position"));
    plan->normals.col(f) = vector3(c.at("normal"));
    planner::Matrix3X deviated(3, static_cast<Eigen::Index>(c.at("deviated").size()));
    for (std::size_t s = 0; s < c.at("deviated").size(); ++s) deviated.col(static_cast<Eigen::Index>(s)) = vector3(c.at("deviated").at(s));
    plan->deviated.push_back(deviated);
  }
  plan->result.feasible = doc.at("feasible").get<bool>();
  plan->result.robust = doc.at("robust").get<bool>();
  plan->result.stage1.posture = v;
  plan->result.stage1.q_distance = doc.at("q_distance").get<double>();
  plan->result.stage1.force_closed = doc.at("force_closure").get<bool>();
  plan->result.stage1.d_prime = doc.at("task_margin").get<double>();
  plan->result.stage1.compatibility = doc.at("compatibility_index").get<double>();
  return plan;
}

}  // namespace graspd::testing
