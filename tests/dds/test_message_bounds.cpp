// The bounds of what graspd reads over DDS (dds/message_bounds.hpp, docs/dds.md "Bounds"): each
// bound holds at its value and refuses one past it by the IDL field; the request document's
// fields under the goal's names.
#include <catch2/catch.hpp>

#include "config/document_file.hpp"
#include "dds/goal_message.hpp"
#include "dds/message_bounds.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"

namespace {

using graspd::dds::checkGoalBounds;
using graspd::dds::MessageBounds;

graspd::GraspGoal goal() {
  return graspd::dds::graspGoal(graspd::config::readDocumentFile(graspd::testing::configPath("scenarios/seed_cylinder_task.yaml")),
                                "seed")
      .goal;
}

const graspd::config::LimitsConfig& limits() {
  static const graspd::config::LimitsConfig l =
      graspd::config::loadDaemonConfig(graspd::testing::configPath("sim/graspd.yaml")).limits;
  return l;
}

// The field of the InvalidInput that checkGoalBounds throws, "" when it takes the goal.
std::string refusedField(const graspd::GraspGoal& g) {
  try {
    checkGoalBounds(g, limits());
  } catch (const graspd::online::InvalidInput& e) {
    return e.field();
  }
  return "";
}

}  // namespace

TEST_CASE("Each bound of a goal holds at its value and refuses one past it, by the IDL field") {
  graspd::GraspGoal g = goal();
  CHECK(refusedField(g).empty());
  g.goal_id(std::string(MessageBounds::kIdBytes, 'i'));
  CHECK(refusedField(g).empty());
  g.goal_id(std::string(MessageBounds::kIdBytes + 1, 'i'));
  CHECK(refusedField(g) == "goal_id");
  g.goal_id("line\nbreak");
  CHECK(refusedField(g) == "goal_id");
  g.goal_id("");
  CHECK(refusedField(g) == "goal_id");
  g = goal();
  g.task().rotation_angles(std::vector<double>(MessageBounds::kTaskStates, 0.1));
  CHECK(refusedField(g).empty());
  g.task().rotation_angles(std::vector<double>(MessageBounds::kTaskStates + 1, 0.1));
  CHECK(refusedField(g) == "task.rotation_angles");
  g.task().rotation_angles(std::vector<double>(100'000, 0.1));
  CHECK(refusedField(g) == "task.rotation_angles");
  g = goal();
  g.task().gravity_states(std::vector<graspd::Vector3>(MessageBounds::kTaskStates + 1));
  CHECK(refusedField(g) == "task.gravity_states");
  g = goal();
  g.object_spec().dimensions({0.02, 0.1, 0.1, 0.1});
  CHECK(refusedField(g) == "object_spec.dimensions");
  g = goal();
  // (w, x, y, z) = (1, 0, 0, 1e-3): ‖q‖ − 1 = 5e-7 passes, (1, 0, 0, 2e-3): 2e-6 does not.
  graspd::Quaternion q;
  q.w(1.0);
  q.z(1e-3);
  g.object_spec().pose().orientation(q);
  CHECK(refusedField(g).empty());
  q.z(2e-3);
  g.object_spec().pose().orientation(q);
  CHECK(refusedField(g) == "object_spec.pose.orientation");
  g = goal();
  g.object_spec().mass(limits().object_mass);
  CHECK(refusedField(g).empty());
  g.object_spec().mass(1e308);
  CHECK(refusedField(g) == "object_spec.mass");
  g.object_spec().mass(-0.1);
  CHECK(refusedField(g) == "object_spec.mass");
  g = goal();
  g.options().use_plan(true);
  g.options().plan().joint_angles(std::vector<double>(MessageBounds::kPlanJoints + 1, 0.0));
  CHECK(refusedField(g) == "options.plan.joint_angles");
  g.options().plan().joint_angles({});
  g.options().plan().contacts(std::vector<graspd::PlannedContact>(MessageBounds::kPlanContacts + 1));
  CHECK(refusedField(g) == "options.plan.contacts");
  graspd::GraspCommand c;
  c.goal_id("");
  CHECK_NOTHROW(graspd::dds::checkCommandBounds(c));
  c.goal_id(std::string(MessageBounds::kIdBytes + 1, 'c'));
  CHECK_THROWS_WITH(graspd::dds::checkCommandBounds(c), Catch::Contains("goal_id"));
}

TEST_CASE("A request document's field is named as the goal's IDL field") {
  using graspd::dds::idlField;
  CHECK(idlField("task.mass") == "object_spec.mass");
  CHECK(idlField("task.rotation_deg[2]") == "task.rotation_angles[2]");
  CHECK(idlField("object.dimensions.radius") == "object_spec.dimensions.radius");
  CHECK(idlField("uncertainty.deviation_radius") == "uncertainty.contact_deviation");
  CHECK(idlField("task.grasp_force") == "task.grasp_force");
  CHECK(idlField("friction") == "friction");
  CHECK(idlField("object_spec.shape") == "object_spec.shape");  // already the goal's name
  CHECK(idlField("object") == "object_spec");
  CHECK(graspd::dds::idlMessage("task.mass", "task.mass: expected (0, 2] kg") == "object_spec.mass: expected (0, 2] kg");
  CHECK(graspd::dds::idlMessage("", "a goal runs") == "a goal runs");
}

TEST_CASE("A reason graspd writes stays within the failure bound, escapes and the cut's length included") {
  using graspd::dds::boundedFailure;
  const std::string fits(MessageBounds::kFailureBytes, 'r');
  CHECK(boundedFailure(fits) == fits);  // at the bound: as it is
  const std::string plain(5000, 'r');
  const std::string cut = boundedFailure(plain);
  CHECK(cut.size() <= MessageBounds::kFailureBytes);
  CHECK(cut.size() > MessageBounds::kFailureBytes / 2);  // most of the bound still says something
  CHECK(cut.rfind(std::string(100, 'r'), 0) == 0);
  CHECK(cut.find("5000") != std::string::npos);  // the length that was cut from
  // Every byte a control character: each escapes to four bytes.
  const std::string controls(5000, '\x01');
  const std::string escaped = boundedFailure(controls);
  CHECK(escaped.size() <= MessageBounds::kFailureBytes);
  CHECK(escaped.rfind("\\x01\\x01", 0) == 0);
}
