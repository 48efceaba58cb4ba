// A plan-request document into a GraspGoal, for graspctl goal; see goal_message.hpp.
#include <cmath>

#include "dds/goal_message.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::dds {

namespace {

using online::InvalidInput;

double number(const config::Json& parent, const std::string& key, const std::string& path) {
  if (!parent.contains(key) || !parent[key].is_number()) throw InvalidInput(path + key, "expected a number");
  return parent[key].get<double>();
}

graspd::Vector3 vector3(const config::Json& v, const std::string& field) {
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    throw InvalidInput(field, "expected three numbers");
  graspd::Vector3 out;
  out.x(v[0].get<double>());
  out.y(v[1].get<double>());
  out.z(v[2].get<double>());
  return out;
}

// A key the goal has no field for passes only with graspd's own value (docs/graspctl-plan.md's
// defaults, which graspd's planner uses for every DDS goal).
void requireDefault(const config::Json& parent, const std::string& key, const config::Json& value,
                    const std::string& path) {
  if (!parent.contains(key) || parent[key] == value) return;
  throw InvalidInput(path + key, "a GraspGoal has no field for it: graspd plans with " + value.dump() +
                                     "; leave it out or use graspctl plan");
}

graspd::ObjectSpec objectSpec(const config::Json& o) {
  graspd::ObjectSpec spec;
  const std::string shape = o.value("shape", std::string());
  const config::Json& d = o.at("dimensions");
  if (shape == "sphere") {
    spec.shape(graspd::SHAPE_SPHERE);
    spec.dimensions({number(d, "radius", "object.dimensions.")});
  } else if (shape == "cylinder") {
    spec.shape(graspd::SHAPE_CYLINDER);
    spec.dimensions({number(d, "radius", "object.dimensions."), number(d, "height", "object.dimensions.")});
  } else if (shape == "box" || shape == "ellipsoid") {
    const char* key = shape == "box" ? "size" : "semi_axes";
    const graspd::Vector3 v = vector3(d.at(key), std::string("object.dimensions.") + key);
    spec.shape(shape == "box" ? graspd::SHAPE_BOX : graspd::SHAPE_ELLIPSOID);
    spec.dimensions({v.x(), v.y(), v.z()});
  } else {
    throw InvalidInput("object.shape", "expected sphere, cylinder, box or ellipsoid");
  }
  if (o.contains("pose")) {
    const config::Json& p = o["pose"];
    if (p.contains("position")) spec.pose().position(vector3(p["position"], "object.pose.position"));
    if (p.contains("orientation")) {
      const config::Json& q = p["orientation"];
      if (!q.is_array() || q.size() != 4) throw InvalidInput("object.pose.orientation", "expected [w, x, y, z]");
      spec.pose().orientation().w(q[0].get<double>());
      spec.pose().orientation().x(q[1].get<double>());
      spec.pose().orientation().y(q[2].get<double>());
      spec.pose().orientation().z(q[3].get<double>());
    }
  } else {
    spec.pose().orientation().w(1.0);
  }
  return spec;
}

graspd::TaskSpec taskSpec(const config::Json& t) {
  graspd::TaskSpec spec;
  spec.grasp_force(number(t, "grasp_force", "task."));
  if (t.contains("q_padding")) spec.q_padding(number(t, "q_padding", "task."));
  if (t.contains("gravity_states")) {
    spec.form(graspd::TASK_GRAVITY_STATES);
    for (std::size_t i = 0; i < t["gravity_states"].size(); ++i)
      spec.gravity_states().push_back(vector3(t["gravity_states"][i], "task.gravity_states[" + std::to_string(i) + "]"));
  } else {
    spec.form(graspd::TASK_ROTATION);
    spec.gravity(vector3(t.at("gravity"), "task.gravity"));
    spec.rotation_axis(vector3(t.at("rotation_axis"), "task.rotation_axis"));
    for (const config::Json& a : t.at("rotation_deg")) spec.rotation_angles().push_back(a.get<double>() * online::kRadiansPerDegree);
  }
  if (t.contains("center_of_mass_uncertainty"))
    spec.center_of_mass_uncertainty(number(t, "center_of_mass_uncertainty", "task."));
  return spec;
}

}  // namespace

GoalFromRequest graspGoal(const config::Json& r, const std::string& goal_id) {
  GoalFromRequest out;
  graspd::GraspGoal& g = out.goal;
  g.goal_id(goal_id);
  requireDefault(r, "cone_edges", 8, "");
  requireDefault(r, "seed", 1, "");
  if (r.contains("torque_scale")) requireDefault(r, "torque_scale", "the object's bounding radius", "");
  if (r.contains("weights")) {
    requireDefault(r["weights"], "compatibility", 1.0, "weights.");
    requireDefault(r["weights"], "d_prime", 0.0, "weights.");
    if (r["weights"].contains("fingers")) throw InvalidInput("weights.fingers", "a GraspGoal has no field for it");
  }
  if (r.contains("optimizer"))
    for (const auto& item : r["optimizer"].items()) {
      if (item.key() == "seed") requireDefault(r["optimizer"], "seed", 1, "optimizer.");
      else if (item.key() == "threads") out.notes.push_back("optimizer.threads left behind: graspd sets its planner's threads");
      else throw InvalidInput("optimizer." + item.key(), "a GraspGoal has no field for it: graspd plans with its defaults");
    }
  if (r.contains("workspace")) out.notes.push_back("workspace left behind: graspd plans inside its own limits.workspace");
  g.object_spec(objectSpec(r.at("object")));
  g.friction(number(r, "friction", ""));
  graspd::UncertaintySpec& u = g.uncertainty();
  u.joint_error(1.5 * online::kRadiansPerDegree);
  if (r.contains("uncertainty")) {
    const config::Json& ur = r["uncertainty"];
    if (ur.contains("joint_error_deg")) u.joint_error(number(ur, "joint_error_deg", "uncertainty.") * online::kRadiansPerDegree);
    if (ur.contains("deviation_radius")) {
      u.contact_deviation_given(true);
      u.contact_deviation(number(ur, "deviation_radius", "uncertainty."));
    }
    requireDefault(ur, "deviated_points", 4, "uncertainty.");
    if (ur.contains("friction_reduction"))
      out.notes.push_back("uncertainty.friction_reduction left behind: it is for graspctl robustness only");
  }
  if (r.contains("task")) {
    g.task(taskSpec(r["task"]));
    g.object_spec().mass(number(r["task"], "mass", "task."));
  } else {
    g.task().form(graspd::TASK_NONE);
  }
  return out;
}

}  // namespace graspd::dds
