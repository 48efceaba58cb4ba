// The bounds of what graspd reads over DDS; see message_bounds.hpp.
#include "dds/message_bounds.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "logging/printable_text.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::dds {

namespace {

using online::InvalidInput;

template <typename Sequence>
void checkCount(const Sequence& s, std::size_t bound, const std::string& field) {
  if (s.size() > bound)
    throw InvalidInput(field, "at most " + std::to_string(bound) + " entries, got " + std::to_string(s.size()));
}

void checkBytes(const std::string& s, std::size_t bound, const std::string& field) {
  if (s.size() > bound)
    throw InvalidInput(field, "at most " + std::to_string(bound) + " bytes, got " + std::to_string(s.size()));
}

void checkPlanBounds(const graspd::GraspPlan& p) {
  checkBytes(p.goal_id(), MessageBounds::kIdBytes, "options.plan.goal_id");
  checkBytes(p.failure(), MessageBounds::kFailureBytes, "options.plan.failure");
  checkCount(p.joint_angles(), MessageBounds::kPlanJoints, "options.plan.joint_angles");
  checkCount(p.contacts(), MessageBounds::kPlanContacts, "options.plan.contacts");
  for (std::size_t i = 0; i < p.contacts().size(); ++i) {
    const std::string field = "options.plan.contacts[" + std::to_string(i) + "]";
    checkBytes(p.contacts()[i].finger(), MessageBounds::kFingerNameBytes, field + ".finger");
    checkCount(p.contacts()[i].deviated(), MessageBounds::kDeviatedPoints, field + ".deviated");
  }
}

}  // namespace

void checkId(const std::string& id, const std::string& field, bool allow_empty) {
  if (id.empty() && !allow_empty) throw InvalidInput(field, "expected a non-empty id (every answer carries it)");
  checkBytes(id, MessageBounds::kIdBytes, field);
  if (!logging::isPrintableUtf8(id))
    throw InvalidInput(field, "expected printable UTF-8 (no control characters), got \"" + logging::printable(id) + "\"");
}

void checkGoalBounds(const graspd::GraspGoal& g, const config::LimitsConfig& limits) {
  checkId(g.goal_id(), "goal_id", false);
  checkCount(g.object_spec().dimensions(), 3, "object_spec.dimensions");
  checkCount(g.task().gravity_states(), MessageBounds::kTaskStates, "task.gravity_states");
  checkCount(g.task().rotation_angles(), MessageBounds::kTaskStates, "task.rotation_angles");
  if (g.options().use_plan()) checkPlanBounds(g.options().plan());
  const graspd::Quaternion& q = g.object_spec().pose().orientation();
  const double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (!(std::abs(norm - 1.0) <= MessageBounds::kUnitTolerance))
    throw InvalidInput("object_spec.pose.orientation", "expected a unit quaternion (|‖q‖ − 1| ≤ 1e-6), got ‖q‖ = " +
                                                           std::to_string(norm));
  const double mass = g.object_spec().mass();
  // 0 without a task: the objects library's mass (the intake looks it up).
  const bool library = mass == 0.0 && g.task().form() == graspd::TASK_NONE;
  if (!library && !(mass > 0.0 && mass <= limits.object_mass))
    throw InvalidInput("object_spec.mass", "expected (0, " + std::to_string(limits.object_mass) +
                                               "] kg (limits.object_mass), got " + std::to_string(mass));
}

void checkCommandBounds(const graspd::GraspCommand& c) { checkId(c.goal_id(), "goal_id", true); }

std::string idlField(const std::string& f) {
  // Longest prefixes first: the request document's key → the goal's IDL field.
  if (f == "object") return "object_spec";
  static const std::array<std::pair<const char*, const char*>, 6> names{{
      {"task.mass", "object_spec.mass"},
      {"task.rotation_deg", "task.rotation_angles"},
      {"uncertainty.joint_error_deg", "uncertainty.joint_error"},
      {"uncertainty.deviation_radius", "uncertainty.contact_deviation"},
      {"uncertainty.center_of_mass_uncertainty", "uncertainty.center_of_mass_uncertainty"},
      {"object.", "object_spec."},  // not "object_spec.…": that is already the goal's name
  }};
  for (const auto& [from, to] : names) {
    const std::string prefix(from);
    if (f.rfind(prefix, 0) == 0) return to + f.substr(prefix.size());
  }
  return f;
}

std::string idlMessage(const std::string& request_field, const std::string& message) {
  if (request_field.empty() || message.rfind(request_field, 0) != 0) return message;
  return idlField(request_field) + message.substr(request_field.size());
}

std::string boundedFailure(const std::string& text) {
  if (text.size() <= MessageBounds::kFailureBytes) return text;
  // printable() keeps max_bytes of the text, then escapes (up to 4 bytes each) and adds its
  // "… (N bytes)": halve what is kept until the whole fits.
  std::size_t keep = MessageBounds::kFailureBytes - 32;
  std::string cut = logging::printable(text, keep);
  while (cut.size() > MessageBounds::kFailureBytes && keep > 1) cut = logging::printable(text, keep /= 2);
  return cut;
}

}  // namespace graspd::dds
