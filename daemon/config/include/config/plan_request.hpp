// PlanRequest: a grasp request — the document of `graspctl plan` and `graspctl robustness`, and
// the goal graspd is given (YAML or JSON; every key is documented in docs/graspctl-plan.md):
// which hand, which object where, friction, cones, the uncertainty, an optional task, the
// weights and the optimiser's settings. parsePlanRequest() is the one validation of a request:
// graspctl and graspd call it, so a bad request gets the same message from both.
//
// Units as everywhere in graspd: m, kg, N, rad inside; keys ending in _deg are degrees. The
// object pose is in the world frame (the arm's base), quaternions are w-x-y-z.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <Eigen/Geometry>

#include "config/hand_config.hpp"
#include "config/json_fields.hpp"
#include "planner/object_shape.hpp"
#include "planner/posture_optimizer.hpp"
#include "planner/task_wrench_set.hpp"

namespace graspd::config {

// The object's dimensions, typed by shape (m; the shape's own frame {O} as object_shape.hpp).
struct SphereDimensions {
  double radius = 0.0;
};
struct CylinderDimensions {
  double radius = 0.0;
  double height = 0.0;  // along z of {O}
};
struct BoxDimensions {
  planner::Vector3 size = planner::Vector3::Zero();  // edge lengths along x, y, z of {O}
};
struct EllipsoidDimensions {
  planner::Vector3 semi_axes = planner::Vector3::Zero();
};
using ObjectDimensions =
    std::variant<SphereDimensions, CylinderDimensions, BoxDimensions, EllipsoidDimensions>;

// "sphere", "cylinder", "box" or "ellipsoid": the request's shape key.
std::string_view shapeName(const ObjectDimensions& dimensions);
// The dimensions as the request writes them ({"radius": …, "height": …}, …).
Json dimensionsJson(const ObjectDimensions& dimensions);

struct ObjectRequest {
  ObjectDimensions dimensions;
  std::shared_ptr<planner::ObjectShape> model;             // built from them, in {O}
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // {O} in the world
  std::string_view shape() const { return shapeName(dimensions); }
};

// Where the contact deviation radius δp came from.
enum class DeviationSource {
  Given,       // uncertainty.deviation_radius
  JointError,  // derived from uncertainty.joint_error_deg (seed §5.3)
};
std::string_view toString(DeviationSource source);  // "given", "joint_error"

struct TaskRequest {
  double mass = 0.0;                        // kg
  std::vector<planner::Vector3> gravity;    // per task state, in {O}, m/s²
  double center_of_mass_uncertainty = 0.0;  // m, half-width of the box
  planner::TaskWrenchSet set;               // in the plan's wrench space
  // task.torque_margin: the plan must hold the task at its contacts within this fraction of
  // every joint's torque limit (planner/held_forces.hpp; graspd's limits.torque_margin). None:
  // not checked. task.contact_uncertainty: δp of that force problem, m.
  std::optional<double> torque_margin;
  double contact_uncertainty = 0.0;
};

struct PlanRequest {
  std::string hand_path;
  HandConfig hand;
  ObjectRequest object;
  std::optional<TaskRequest> task;
  planner::PlannerSettings settings;  // problem.wrench, q, task, weights, deviation filled in
  double joint_error = 0.0;           // rad
  DeviationSource deviation_source = DeviationSource::JointError;
  planner::Vector3 workspace_center = planner::Vector3::Zero();  // world, m
  double workspace_radius = 1.0;                                 // m
  // The table the object rests on (workspace.table_height, world z, m): the hand keeps
  // table_clearance above it (settings.problem.support). None: no table is known.
  std::optional<double> table_height;
  double table_clearance = 0.003;  // m: a fingertip's pad thickness off the table surface
  double friction_reduction = 1.0;                               // k of the robustness study
};

// A hand file already read (graspd's own, loaded at start or SIGHUP): a request that names the
// same file (std::filesystem::equivalent) takes this configuration instead of reading and
// parsing the file again (2.3 ms of a goal's way to its plan in a profile of bench_dds).
struct LoadedHand {
  std::string path;
  const HandConfig* config = nullptr;
};

// `base_dir`: where relative paths (the hand file) are resolved. Throws planner::InvalidInput
// naming the field: unknown keys, an unknown hand, bad dimensions, μ ≤ 0, an object out of the
// arm's reach, a task without disturbances, …
PlanRequest parsePlanRequest(const Json& document, const std::string& base_dir, const LoadedHand& loaded = {});

// Throws InvalidInput naming `field` when the object's surface lies beyond what the wrist
// (workspace_center, workspace_radius) and the fingers can reach.
void checkObjectInReach(const PlanRequest& request, const std::string& field);

// The `object` entry alone (shape, dimensions, pose), with the same checks and messages.
ObjectRequest parseObjectRequest(const Json& object);

// The force check of task.torque_margin (planner/held_forces.hpp) for this task: the weight in
// each state, its centre-of-mass box, the torque limit each joint may use (N·m, the hand's
// joint order), δp (m).
planner::HeldForces heldForcesFor(const TaskRequest& task, std::vector<double> torque_limits, double contact_uncertainty);

// Reads a request file (YAML by extension, else JSON) and parses it, resolving paths against
// the file's folder.
PlanRequest readPlanRequest(const std::string& path);

// A request given as text (JSON when it starts with '{', else YAML); `source` names it in
// error messages, `base_dir` resolves its paths.
PlanRequest parsePlanRequestText(const std::string& text, const std::string& source,
                                 const std::string& base_dir, const LoadedHand& loaded = {});

}  // namespace graspd::config
