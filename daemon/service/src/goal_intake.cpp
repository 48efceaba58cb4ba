// Goals into sequencer goals; see goal_intake.hpp.
#include "service/goal_intake.hpp"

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

}  // namespace

sequencer::GraspGoal parseGoal(const GoalRequest& request, const config::DaemonConfig& config) {
  using online::InvalidInput;
  if (request.hold_time && !(*request.hold_time >= 0.0 && *request.hold_time <= 3600.0))
    throw InvalidInput("options.hold_time", "expected 0 … 3600 s");
  if (request.center_of_mass_uncertainty &&
      !(*request.center_of_mass_uncertainty >= 0.0 && *request.center_of_mass_uncertainty <= 0.5))
    throw InvalidInput("options.center_of_mass_uncertainty", "expected 0 … 0.5 m");
  auto parsed = std::make_shared<config::PlanRequest>(
      config::parsePlanRequestText(request.document, request.source, request.base_dir));
  if (parsed->hand.model.jointCount() != config.hand.model.jointCount() ||
      parsed->hand.model.fingerCount() != config.hand.model.fingerCount())
    throw InvalidInput("hand", "the request's hand (" + parsed->hand_path + ") is not the hand graspd drives (" +
                                   config.hand_path + ")");
  // graspd, not the goal, decides how many cores the planner may take from the other threads.
  parsed->settings.threads = config.worker.planner_threads;
  sequencer::GraspGoal goal;
  goal.id = request.id;
  goal.skip_task = request.skip_task;
  goal.hold_time = request.hold_time;
  goal.center_of_mass_uncertainty = request.center_of_mass_uncertainty;
  goal.plan = request.plan;
  if (parsed->task) {
    goal.mass = parsed->task->mass;
  } else {
    const config::ObjectEntry* known = nullptr;
    for (const config::ObjectEntry& e : config.objects)
      if (sameObject(e.object, parsed->object)) known = &e;
    if (known == nullptr)
      throw InvalidInput("task.mass", "required: the request has no task and its object is not in the "
                                      "configuration's objects library");
    goal.mass = known->mass;
  }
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
