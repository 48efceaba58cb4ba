// Goals into sequencer goals; see goal_intake.hpp.
#include "service/goal_intake.hpp"

#include "config/table_plane.hpp"
#include "service_settings.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner_online/invalid_input.hpp"

namespace graspd::service {

namespace {

bool sameObject(const config::Json& entry, const config::ObjectRequest& object) {
  config::Json dims = entry.value("dimensions", config::Json());
  return entry.value("shape", std::string()) == object.shape() && dims == config::dimensionsJson(object.dimensions);
}

constexpr double kStandardGravity = 9.81;  // m/s², the weight of a goal without a task
// m/s², the largest gravity (with the task's accelerations) a task state may hold: 2 g. A task
// of a lab's hand turns and carries an object; beyond 2 g it is a typo or a hostile goal.
constexpr double kMaxTaskGravity = 2.0 * kStandardGravity;

// A number as people read it (3 significant digits), with its unit.
std::string quantity(double v, const char* unit) {
  std::ostringstream s;
  s.precision(3);
  s << v << unit;
  return s.str();
}
std::string newtons(double f) { return quantity(f, " N"); }

// The configured limits no goal can raise, and the weight no force of this hand can hold: every
// fingertip force lies in its cone, so |f_i| ≤ f_n,i·√(1+μ²), and the forces' sum ≤ Σ|f_i| must
// carry m·g — with Σf_n at most F_G (the task's grasp force) and each f_n at most the
// fingertip limit. Necessary conditions only: the planner and the force LP decide the rest.
void checkMass(double mass, const config::LimitsConfig& limits) {
  if (!(mass > 0.0 && mass <= limits.object_mass))
    throw online::InvalidInput("task.mass", "expected (0, " + quantity(limits.object_mass, "] kg") +
                                                " (limits.object_mass), got " + quantity(mass, " kg"));
}

// The largest gravity the goal's object must be held against: the task's, each state's bounded
// by kMaxTaskGravity; without a task, standard gravity.
double heaviestGravity(const config::PlanRequest& parsed) {
  if (!parsed.task) return kStandardGravity;
  double heaviest = 0.0;
  for (std::size_t k = 0; k < parsed.task->gravity.size(); ++k) {
    const double g = parsed.task->gravity[k].norm();
    if (!(g <= kMaxTaskGravity))
      throw online::InvalidInput("task.gravity_states[" + std::to_string(k) + "]",
                                 "expected |g| ≤ " + quantity(kMaxTaskGravity, " m/s²") + " (2 g), got " +
                                     quantity(g, " m/s²"));
    heaviest = std::max(heaviest, g);
  }
  return heaviest;
}

void checkGoalBounds(const config::PlanRequest& parsed, double mass, const config::DaemonConfig& config) {
  using online::InvalidInput;
  const config::LimitsConfig& limits = config.limits;
  checkMass(mass, limits);
  const double radius = parsed.object.model->boundingRadius();
  if (radius > limits.object_radius)
    throw InvalidInput("object.dimensions", "the object's bounding radius " + quantity(radius, " m") + " exceeds " +
                                                quantity(limits.object_radius, " m") + " (limits.object_radius)");
  const double mu = parsed.settings.problem.wrench.friction;
  if (!(mu >= limits.friction_min && mu <= limits.friction_max))
    throw InvalidInput("friction", "expected " + quantity(limits.friction_min, "") + " … " +
                                       quantity(limits.friction_max, "") + " (limits.friction), got " + quantity(mu, ""));
  const double weight = mass * heaviestGravity(parsed);
  const double cone = std::sqrt(1.0 + mu * mu);
  const double fingers = static_cast<double>(config.hand.model.fingerCount());
  if (weight > fingers * limits.fingertip_force * cone)
    throw InvalidInput("task.mass", "no force of this hand holds it: its weight " + newtons(weight) + " exceeds " +
                                        std::to_string(config.hand.model.fingerCount()) + " fingertips × " +
                                        newtons(limits.fingertip_force) + " (limits.fingertip_force) × √(1+μ²)");
  // F_G is a sum of normal forces: more than every fingertip's limit together is no bound at all.
  if (parsed.task && !(parsed.task->set.grasp_force <= fingers * limits.fingertip_force))
    throw InvalidInput("task.grasp_force", "expected ≤ " + std::to_string(config.hand.model.fingerCount()) +
                                               " fingertips × " + newtons(limits.fingertip_force) +
                                               " (limits.fingertip_force), got " + newtons(parsed.task->set.grasp_force));
  if (parsed.task && weight > parsed.task->set.grasp_force * cone)
    throw InvalidInput("task.grasp_force", "no force within it holds the object: its weight " + newtons(weight) +
                                               " exceeds F_G × √(1+μ²) = " + newtons(parsed.task->set.grasp_force * cone));
}

}  // namespace

sequencer::GraspGoal parseGoal(const GoalRequest& request, const config::DaemonConfig& config) {
  using online::InvalidInput;
  if (request.hold_time && !(*request.hold_time >= 0.0 && *request.hold_time <= 3600.0))
    throw InvalidInput("options.hold_time", "expected 0 … 3600 s");
  if (request.center_of_mass_uncertainty &&
      !(*request.center_of_mass_uncertainty >= 0.0 && *request.center_of_mass_uncertainty <= 0.5))
    throw InvalidInput("options.center_of_mass_uncertainty", "expected 0 … 0.5 m");
  if (request.mass) checkMass(*request.mass, config.limits);  // before the costly parse
  auto parsed = std::make_shared<config::PlanRequest>(
      config::parsePlanRequestText(request.document, request.source, request.base_dir, {config.hand_path, &config.hand}));
  if (parsed->hand.model.jointCount() != config.hand.model.jointCount() ||
      parsed->hand.model.fingerCount() != config.hand.model.fingerCount())
    throw InvalidInput("hand", "the request's hand (" + parsed->hand_path + ") is not the hand graspd drives (" +
                                   config.hand_path + ")");
  // graspd, not the goal, decides how many cores the planner may take from the other threads.
  parsed->settings.threads = config.worker.planner_threads;
  // The lab's table, unless the request names its own.
  if (!parsed->table_height && config.limits.table_height) {
    parsed->table_height = config.limits.table_height;
    parsed->table_clearance = config.limits.table_clearance;
    parsed->settings.problem.support =
        config::tablePlane(parsed->object, *parsed->table_height, parsed->table_clearance, "limits.workspace.table_height");
  }
  // The lab's pad tilt, unless the request names its own.
  if (!parsed->settings.problem.pad_tilt && config.limits.pad_tilt_max) {
    planner::PadTilt pad;
    pad.max_tilt = *config.limits.pad_tilt_max;
    pad.contact_radius = config.limits.fingertip_contact_radius;
    parsed->settings.problem.pad_tilt = pad;
  }
  // The lab's force check, unless the request names its own: with the goal's centre-of-mass box.
  if (config.limits.plan_held_forces && parsed->task && !parsed->settings.problem.held_forces) {
    // The very limits FORCE solves with (service_settings.hpp).
    planner::HeldForces held = config::heldForcesFor(*parsed->task, forceTorqueLimits(config), config.uncertainty.contact_uncertainty);
    if (request.center_of_mass_uncertainty) held.center_of_mass_uncertainty = *request.center_of_mass_uncertainty;
    parsed->settings.problem.held_forces = std::move(held);
  }
  sequencer::GraspGoal goal;
  goal.id = request.id;
  goal.skip_task = request.skip_task;
  goal.hold_time = request.hold_time;
  goal.center_of_mass_uncertainty = request.center_of_mass_uncertainty;
  goal.plan = request.plan;
  goal.pose_source = request.pose_source;
  goal.observed = request.observed;
  if (parsed->task) {
    goal.mass = parsed->task->mass;
    if (request.mass && *request.mass != goal.mass)
      throw InvalidInput("task.mass", "differs from the goal's object mass");
  } else if (request.mass) {
    goal.mass = *request.mass;
  } else {
    const config::ObjectEntry* known = nullptr;
    for (const config::ObjectEntry& e : config.objects)
      if (sameObject(e.object, parsed->object)) known = &e;
    if (known == nullptr)
      throw InvalidInput("task.mass", "required: the request has no task and its object is not in the "
                                      "configuration's objects library");
    goal.mass = known->mass;
  }
  checkGoalBounds(*parsed, goal.mass, config);
  goal.request = std::move(parsed);
  return goal;
}

GoalRequest goalFromFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw online::InvalidInput(path, "cannot open the goal file");
  std::ostringstream text;
  text << file.rdbuf();
  GoalRequest r;
  r.id = std::filesystem::path(path).stem().string();
  r.document = text.str();
  r.source = path;
  r.base_dir = std::filesystem::absolute(path).parent_path().string();
  return r;
}

}  // namespace graspd::service
