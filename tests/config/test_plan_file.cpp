// The plan file of graspctl plan read back (config/plan_file.hpp): the seed task's stored plan
// gives the file's numbers, its joint angles in rad (checked against the degrees by hand), and a
// posture whose {H} in {O} puts the wrist back where the file says; each broken or foreign file
// is refused by the field at fault.
#include <catch2/catch.hpp>

#include <cmath>

#include "config/document_file.hpp"
#include "config/plan_file.hpp"
#include "planner_online/hand_posture.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"

using graspd::config::Json;
using graspd::config::plannedGraspFromFile;

namespace {

const graspd::config::PlanRequest& seedRequest() {
  static const auto r = graspd::config::readPlanRequest(graspd::testing::configPath("scenarios/seed_cylinder_task.yaml"));
  return r;
}

Json seedPlan() {
  return graspd::config::readDocumentFile(std::string(GRASPD_SOURCE_DIR) + "/tests/planner/reference_plans/seed_cylinder_task.plan.json");
}

std::string refusal(const Json& file) {
  try {
    (void)plannedGraspFromFile(file, seedRequest());
  } catch (const graspd::online::InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("The seed task's plan file reads back as the file says", "[config]") {
  const Json file = seedPlan();
  const graspd::config::PlannedGrasp plan = plannedGraspFromFile(file, seedRequest());
  // The thumb's flexion_2, the third joint: 17.866048270349648° = 0.311822… rad.
  CHECK(plan.result.stage1.posture[2] == Approx(17.866048270349648 * M_PI / 180.0).epsilon(1e-15));
  CHECK(plan.wrist_in_world.translation().x() == file["wrist_pose"]["position"][0].get<double>());
  CHECK(plan.contacts.col(4).z() == file["contacts"][4]["position"][2].get<double>());
  CHECK(plan.deviated[0].cols() == 4);
  CHECK(plan.result.feasible);
  CHECK(plan.result.stage1.q_distance == file["q_distance"].get<double>());
  CHECK(plan.contact_radius == 0.0);  // the seed's tip points, and so a file older than the key:
  Json older = file;
  older.erase("contact_radius");
  CHECK(plannedGraspFromFile(older, seedRequest()).contact_radius == 0.0);
  // {H} in {O}, from the posture's last six, placed by the object's pose, is the file's wrist.
  const int n = seedRequest().hand.model.jointCount();
  Eigen::Isometry3d hand_in_object = Eigen::Isometry3d::Identity();
  hand_in_object.translation() = plan.result.stage1.posture.segment<3>(n);
  const Eigen::Vector3d r = plan.result.stage1.posture.tail<3>();
  hand_in_object.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  const Eigen::Isometry3d wrist = seedRequest().object.pose * hand_in_object;
  CHECK((wrist.translation() - plan.wrist_in_world.translation()).norm() < 1e-12);
  CHECK(wrist.linear().isApprox(plan.wrist_in_world.linear(), 1e-12));
}

TEST_CASE("A broken or foreign plan file is refused by its field", "[config]") {
  const auto expect = [](Json file, const std::string& field, const std::string& words) {
    const std::string why = refusal(file);
    INFO(why);
    CHECK(why.rfind(field + ":", 0) == 0);
    CHECK_THAT(why, Catch::Contains(words));
  };
  Json f = seedPlan();
  f["feasible"] = false;
  f["failure"] = "stage 1: joint limits";
  expect(f, "feasible", "not feasible: stage 1: joint limits");
  f = seedPlan(); f["object"]["shape"] = "sphere"; expect(f, "object.shape", "made for a sphere");
  f = seedPlan(); f["object"]["dimensions"]["radius"] = 0.0226; expect(f, "object.dimensions.radius", "made for 0.0226 m");
  f = seedPlan(); f["object"]["pose"]["position"][0] = 0.551; expect(f, "object.pose", "another pose");
  f = seedPlan(); f["joint_angles_deg"]["ring"].erase("flexion_1"); expect(f, "joint_angles_deg.ring.flexion_1", "missing");
  f = seedPlan(); f["joint_angles_deg"]["index"]["abduction"] = "ten"; expect(f, "joint_angles_deg.index.abduction", "number");
  f = seedPlan(); f["wrist_pose"]["orientation"] = Json::array({1.0, 0.1, 0.0, 0.0}); expect(f, "wrist_pose.orientation", "unit quaternion");
  f = seedPlan(); f["wrist_pose"].erase("position"); expect(f, "wrist_pose.position", "missing");
  f = seedPlan(); f["contacts"].erase(4); expect(f, "contacts", "one per finger (5), got 4");
  f = seedPlan(); f["contacts"][1]["finger"] = "thumb"; expect(f, "contacts[1].finger", "expected \"index\"");
  f = seedPlan(); f["contacts"][2]["normal"] = Json::array({0.0, 1.0}); expect(f, "contacts[2].normal", "");
  f = seedPlan();
  for (int k = 0; k < 70; ++k) f["contacts"][3]["deviated"].push_back(Json::array({0.5, 0.0, 0.25}));
  expect(f, "contacts[3].deviated", "at most 64");
  f = seedPlan(); f.erase("q_distance"); expect(f, "q_distance", "missing");
  for (const Json& radius : {Json(-0.001), Json(0.021), Json("3 mm")}) {
    f = seedPlan(); f["contact_radius"] = radius; expect(f, "contact_radius", "");
  }
  expect(Json::array(), "plan", "");
}
