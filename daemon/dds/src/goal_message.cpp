// GraspGoal ↔ plan-request document; see goal_message.hpp.
#include "dds/goal_message.hpp"

#include <cmath>

#include "dds/plan_message.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::dds {

namespace {

using online::InvalidInput;

// rad → the request's degrees. Rounded to 1e-9° (2e-11 rad, far below any joint's resolution) so
// that a request sent as a goal comes back with its own numbers (30° → rad → 29.999999999999996°
// otherwise), and graspd plans exactly what `graspctl plan` plans for the same file.
double degrees(double rad) { return std::round(rad / online::kRadiansPerDegree * 1e9) / 1e9; }

double finite(double v, const std::string& field) {
  if (!std::isfinite(v)) throw InvalidInput(field, "expected a finite number");
  return v;
}

config::Json vector3(const graspd::Vector3& v, const std::string& field) {
  return config::Json::array({finite(v.x(), field + ".x"), finite(v.y(), field + ".y"), finite(v.z(), field + ".z")});
}

config::Json dimensions(const graspd::ObjectSpec& o) {
  const std::vector<double>& d = o.dimensions();
  auto expect = [&](std::size_t n, const char* names, const char* shape) {
    if (d.size() != n)
      throw InvalidInput("object_spec.dimensions", "expected " + std::to_string(n) + " values (" + names + ") for a " +
                                                       shape + ", got " + std::to_string(d.size()));
    for (std::size_t i = 0; i < n; ++i) finite(d[i], "object_spec.dimensions[" + std::to_string(i) + "]");
  };
  switch (o.shape()) {
    case graspd::SHAPE_SPHERE: expect(1, "radius", "sphere"); return {{"radius", d[0]}};
    case graspd::SHAPE_CYLINDER: expect(2, "radius, height", "cylinder"); return {{"radius", d[0]}, {"height", d[1]}};
    case graspd::SHAPE_BOX: expect(3, "x, y, z", "box"); return {{"size", config::Json::array({d[0], d[1], d[2]})}};
    case graspd::SHAPE_ELLIPSOID:
      expect(3, "a, b, c", "ellipsoid");
      return {{"semi_axes", config::Json::array({d[0], d[1], d[2]})}};
  }
  throw InvalidInput("object_spec.shape", "unknown shape " + std::to_string(static_cast<int>(o.shape())) +
                                              "; expected SHAPE_SPHERE, SHAPE_CYLINDER, SHAPE_BOX or SHAPE_ELLIPSOID");
}

const char* shapeKey(graspd::ObjectShape s) {
  switch (s) {
    case graspd::SHAPE_SPHERE: return "sphere";
    case graspd::SHAPE_CYLINDER: return "cylinder";
    case graspd::SHAPE_BOX: return "box";
    case graspd::SHAPE_ELLIPSOID: return "ellipsoid";
  }
  return "";
}

config::Json object(const graspd::ObjectSpec& o) {
  config::Json dims = dimensions(o);  // first: it names a bad shape
  const graspd::Quaternion& q = o.pose().orientation();
  return {{"shape", shapeKey(o.shape())},
          {"dimensions", dims},
          {"pose",
           {{"position", vector3(o.pose().position(), "object_spec.pose.position")},
            {"orientation", config::Json::array({finite(q.w(), "object_spec.pose.orientation.w"),
                                                 finite(q.x(), "object_spec.pose.orientation.x"),
                                                 finite(q.y(), "object_spec.pose.orientation.y"),
                                                 finite(q.z(), "object_spec.pose.orientation.z")})}}}};
}

config::Json task(const graspd::GraspGoal& g) {
  const graspd::TaskSpec& t = g.task();
  config::Json j = {{"mass", finite(g.object_spec().mass(), "object_spec.mass")},
                    {"grasp_force", finite(t.grasp_force(), "task.grasp_force")}};
  if (t.q_padding() != 0.0) j["q_padding"] = finite(t.q_padding(), "task.q_padding");
  if (t.form() == graspd::TASK_GRAVITY_STATES) {
    config::Json states = config::Json::array();
    for (std::size_t i = 0; i < t.gravity_states().size(); ++i)
      states.push_back(vector3(t.gravity_states()[i], "task.gravity_states[" + std::to_string(i) + "]"));
    j["gravity_states"] = states;
  } else if (t.form() == graspd::TASK_ROTATION) {
    j["gravity"] = vector3(t.gravity(), "task.gravity");
    j["rotation_axis"] = vector3(t.rotation_axis(), "task.rotation_axis");
    config::Json angles = config::Json::array();
    for (std::size_t i = 0; i < t.rotation_angles().size(); ++i)
      angles.push_back(degrees(finite(t.rotation_angles()[i], "task.rotation_angles[" + std::to_string(i) + "]")));
    j["rotation_deg"] = angles;
  } else {
    throw InvalidInput("task.form", "unknown form " + std::to_string(static_cast<int>(t.form())) +
                                        "; expected TASK_NONE, TASK_GRAVITY_STATES or TASK_ROTATION");
  }
  if (t.center_of_mass_uncertainty() != 0.0)
    j["center_of_mass_uncertainty"] = finite(t.center_of_mass_uncertainty(), "task.center_of_mass_uncertainty");
  return j;
}

}  // namespace

config::Json requestDocument(const graspd::GraspGoal& g, const std::string& hand_path, const config::LimitsConfig& limits) {
  config::Json doc = {{"description", "DDS goal " + g.goal_id()},
                      {"hand", hand_path},
                      {"object", object(g.object_spec())},
                      {"friction", finite(g.friction(), "friction")}};
  config::Json u = {{"joint_error_deg", degrees(finite(g.uncertainty().joint_error(), "uncertainty.joint_error"))}};
  if (g.uncertainty().contact_deviation_given())
    u["deviation_radius"] = finite(g.uncertainty().contact_deviation(), "uncertainty.contact_deviation");
  doc["uncertainty"] = u;
  if (g.task().form() != graspd::TASK_NONE) doc["task"] = task(g);
  doc["workspace"] = {{"center", config::vectorJson(limits.workspace_center)}, {"radius", limits.workspace_radius}};
  return doc;
}

service::GoalRequest goalRequest(const graspd::GraspGoal& g, const config::DaemonConfig& config) {
  service::GoalRequest r;
  r.id = g.goal_id();
  r.source = "DDS goal \"" + g.goal_id() + "\"";
  r.document = requestDocument(g, config.hand_path, config.limits).dump();
  // Without a task, a mass of 0 leaves it to the configuration's objects library.
  if (g.task().form() != graspd::TASK_NONE || g.object_spec().mass() != 0.0)
    r.mass = finite(g.object_spec().mass(), "object_spec.mass");
  const graspd::GoalOptions& o = g.options();
  r.skip_task = o.skip_task();
  if (finite(o.hold_time(), "options.hold_time") > 0.0) r.hold_time = o.hold_time();
  switch (o.pose_source()) {
    case graspd::POSE_FROM_GOAL: r.pose_source = sequencer::ObjectPoseSource::Goal; break;
    case graspd::POSE_FROM_LAST_PUT_DOWN: r.pose_source = sequencer::ObjectPoseSource::LastPutDown; break;
    case graspd::POSE_FROM_TOPIC: r.pose_source = sequencer::ObjectPoseSource::Topic; break;  // the adapter adds the sample
    default:
      throw InvalidInput("options.pose_source", "unknown source " + std::to_string(static_cast<int>(o.pose_source())) +
                                                    "; expected POSE_FROM_GOAL, POSE_FROM_LAST_PUT_DOWN or POSE_FROM_TOPIC");
  }
  if (g.uncertainty().center_of_mass_given())
    r.center_of_mass_uncertainty = finite(g.uncertainty().center_of_mass_uncertainty(), "uncertainty.center_of_mass_uncertainty");
  if (o.use_plan())
    r.plan = plannedGrasp(o.plan(), config.hand.model, isometry(g.object_spec().pose(), "object_spec.pose"));
  return r;
}

}  // namespace graspd::dds
