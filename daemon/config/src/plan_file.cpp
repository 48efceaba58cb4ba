// A plan file read back; see plan_file.hpp.
#include "config/plan_file.hpp"

#include <cmath>

#include "planner/fingertip_contact.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/hand_posture.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::config {

namespace {

using online::InvalidInput;

constexpr std::size_t kMaxDeviated = 64;
constexpr double kSamePose = 1e-9;  // m and rad: the same object pose, to the file's 17 digits

const Json& member(const Json& parent, const std::string& path, const std::string& key) {
  const std::string field = fieldPath(path, key);
  if (!parent.is_object() || !parent.contains(key)) throw InvalidInput(field, "missing");
  return parent[key];
}

Eigen::Isometry3d pose(const Json& j, const std::string& path) {
  requireObject(j, path);
  const Json& q = requireArray(member(j, path, "orientation"), path + ".orientation");
  if (q.size() != 4) throw InvalidInput(path + ".orientation", "expected [w, x, y, z]");
  const Eigen::Quaterniond o(readNumber(q[0], path + ".orientation"), readNumber(q[1], path + ".orientation"),
                             readNumber(q[2], path + ".orientation"), readNumber(q[3], path + ".orientation"));
  if (!(std::abs(o.norm() - 1.0) <= 1e-6)) throw InvalidInput(path + ".orientation", "expected a unit quaternion (|‖q‖ − 1| ≤ 1e-6)");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = o.normalized().toRotationMatrix();
  t.translation() = readVector3(member(j, path, "position"), path + ".position");
  return t;
}

void requireSameObject(const Json& object, const PlanRequest& request) {
  const std::string shape = readString(member(object, "object", "shape"), "object.shape");
  if (shape != request.object.shape())
    throw InvalidInput("object.shape", "the plan was made for a " + shape + ", the goal's object is a " + std::string(request.object.shape()));
  const Json& dims = requireObject(member(object, "object", "dimensions"), "object.dimensions");
  const Json want = dimensionsJson(request.object.dimensions);
  for (const auto& [key, value] : want.items()) {
    const std::string field = "object.dimensions." + key;
    const Json& got = member(dims, "object.dimensions", key);
    const bool same = value.is_array() ? (readVector3(got, field) - readVector3(value, field)).norm() <= kSamePose
                                       : std::abs(readNumber(got, field) - value.get<double>()) <= kSamePose;
    if (!same) throw InvalidInput(field, "the plan was made for " + got.dump() + " m, the goal's object has " + value.dump() + " m");
  }
  const Eigen::Isometry3d planned = pose(member(object, "object", "pose"), "object.pose");
  const Eigen::AngleAxisd turn(planned.linear().transpose() * request.object.pose.linear());
  if (!((planned.translation() - request.object.pose.translation()).norm() <= kSamePose && std::abs(turn.angle()) <= kSamePose))
    throw InvalidInput("object.pose", "the plan was made for the object at another pose than the goal's (plan the goal, or give "
                                      "the goal the plan's object pose)");
}

Eigen::VectorXd jointAngles(const Json& file, const PlanRequest& request) {
  const online::HandModel& hand = request.hand.model;
  const Json& angles = requireObject(member(file, "", "joint_angles_deg"), "joint_angles_deg");
  Eigen::VectorXd q(hand.jointCount());
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const std::string finger = hand.finger_names[static_cast<std::size_t>(f)];
    const Json& joints = requireObject(member(angles, "joint_angles_deg", finger), "joint_angles_deg." + finger);
    for (int k = 0; k < hand.fingers[static_cast<std::size_t>(f)].actuated_count; ++k) {
      const std::string& name = request.hand.joints[static_cast<std::size_t>(k)].name;
      const std::string path = "joint_angles_deg." + finger;
      q[hand.jointOffset(f) + k] = readNumber(member(joints, path, name), path + "." + name) * online::kRadiansPerDegree;
    }
  }
  return q;
}

void readContacts(const Json& file, const PlanRequest& request, PlannedGrasp& plan) {
  const online::HandModel& hand = request.hand.model;
  const Json& contacts = requireArray(member(file, "", "contacts"), "contacts");
  if (static_cast<int>(contacts.size()) != hand.fingerCount())
    throw InvalidInput("contacts", "expected one per finger (" + std::to_string(hand.fingerCount()) + "), got " + std::to_string(contacts.size()));
  plan.contacts.resize(3, hand.fingerCount());
  plan.normals.resize(3, hand.fingerCount());
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const std::string path = "contacts[" + std::to_string(f) + "]";
    const Json& c = contacts[static_cast<std::size_t>(f)];
    const std::string& finger = hand.finger_names[static_cast<std::size_t>(f)];
    if (readString(member(c, path, "finger"), path + ".finger") != finger)
      throw InvalidInput(path + ".finger", "expected \"" + finger + "\" (the hand's fingers in order)");
    plan.contacts.col(f) = readVector3(member(c, path, "position"), path + ".position");
    plan.normals.col(f) = readVector3(member(c, path, "normal"), path + ".normal");
    const Json& deviated = requireArray(member(c, path, "deviated"), path + ".deviated");
    if (deviated.size() > kMaxDeviated) throw InvalidInput(path + ".deviated", "at most 64 points");
    planner::Matrix3X points(3, static_cast<Eigen::Index>(deviated.size()));
    for (std::size_t s = 0; s < deviated.size(); ++s)
      points.col(static_cast<Eigen::Index>(s)) = readVector3(deviated[s], path + ".deviated[" + std::to_string(s) + "]");
    plan.deviated.push_back(points);
  }
}

bool flag(const Json& file, const char* key) { return file.contains(key) && file[key].is_boolean() && file[key].get<bool>(); }

}  // namespace

PlannedGrasp plannedGraspFromFile(const Json& file, const PlanRequest& request) {
  requireObject(file, "plan");
  if (!flag(file, "feasible"))
    throw InvalidInput("feasible", "the plan file's plan is not feasible" +
                                       (file.contains("failure") && file["failure"].is_string() ? ": " + file["failure"].get<std::string>() : std::string()));
  requireSameObject(member(file, "", "object"), request);
  PlannedGrasp plan;
  plan.wrist_in_world = pose(member(file, "", "wrist_pose"), "wrist_pose");
  // The posture vector of hand_posture.hpp: the joints, then {H} in {O}.
  const Eigen::Isometry3d hand_in_object = request.object.pose.inverse() * plan.wrist_in_world;
  Eigen::VectorXd v(request.hand.model.jointCount() + 6);
  v.head(request.hand.model.jointCount()) = jointAngles(file, request);
  v.segment<3>(request.hand.model.jointCount()) = hand_in_object.translation();
  v.tail<3>() = online::rotationVectorFrom(hand_in_object.linear());
  readContacts(file, request, plan);
  // Older plans name no sphere: their contacts are the tip points.
  plan.contact_radius = file.contains("contact_radius") ? readNumber(file["contact_radius"], "contact_radius") : 0.0;
  planner::requireContactRadius(plan.contact_radius, "contact_radius");
  plan.result.feasible = true;
  plan.result.robust = flag(file, "robust");
  plan.result.stage1.posture = v;
  plan.result.stage1.force_closed = flag(file, "force_closure");
  plan.result.stage1.q_distance = readNumber(member(file, "", "q_distance"), "q_distance");
  const char* margin = file.contains("task_margin") ? "task_margin" : "d_prime";
  plan.result.stage1.d_prime = readNumber(member(file, "", margin), margin);
  plan.result.stage1.compatibility = readNumber(member(file, "", "compatibility_index"), "compatibility_index");
  return plan;
}

}  // namespace graspd::config
