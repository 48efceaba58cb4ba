// Hand models from YAML: the document reader's typing rules and errors, the DLR/HIT II and the
// generic three-finger hand loaded with their solids and ordering, and forward
// kinematics of the three-finger hand against poses computed by hand.
#include <catch2/catch.hpp>

#include <numbers>

#include "config/document_file.hpp"
#include "config/hand_config.hpp"
#include "planner/closing_posture.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"

using namespace graspd::planner;
using graspd::config::loadHandConfig;
using graspd::config::parseYaml;
using graspd::testing::configPath;

TEST_CASE("YAML scalars are typed as YAML 1.2 reads them, quoted ones stay strings") {
  const auto doc = parseYaml(
      "a: 42\nb: -4.5e-3\nc: true\nd: ~\ne: \"42\"\nf: text\ng: [1, 2.5]\nh: {x: .inf}\n", "t");
  CHECK(doc["a"].is_number_integer());
  CHECK(doc["a"].get<int>() == 42);
  CHECK(doc["b"].get<double>() == Approx(-4.5e-3).epsilon(1e-15));
  CHECK(doc["c"].get<bool>());
  CHECK(doc["d"].is_null());
  CHECK(doc["e"].is_string());
  CHECK(doc["e"].get<std::string>() == "42");
  CHECK(doc["f"].get<std::string>() == "text");
  CHECK(doc["g"][1].get<double>() == 2.5);
  CHECK(std::isinf(doc["h"]["x"].get<double>()));
}

TEST_CASE("YAML errors name the source and the line") {
  CHECK_THROWS_WITH(parseYaml("a: 1\nb: [1, 2\n", "hand.yaml"),
                    Catch::Contains("hand.yaml") && Catch::Contains("line"));
  CHECK_THROWS_WITH(parseYaml("a: 1\na: 2\n", "hand.yaml"),
                    Catch::Contains("line 2") && Catch::Contains("duplicate key"));
}

TEST_CASE("the DLR/HIT II YAML model carries the planner's constraints") {
  const auto hand = loadHandConfig(configPath("hands/dlr_hit2.yaml"));
  const HandModel& m = hand.model;
  REQUIRE(m.fingerCount() == 5);
  CHECK(m.jointCount() == 15);
  CHECK(m.jointOffset(3) == 9);
  CHECK(m.fingerIndex("ring") == 3);
  CHECK(m.fingerIndex("sixth") == -1);
  CHECK(m.abduction_joint == 0);
  CHECK(m.abduction_order == std::vector<int>{1, 2, 3, 4});
  REQUIRE(m.link_capsules[2].size() == 3);
  CHECK(m.link_capsules[2][0].row == 1);
  CHECK(m.link_capsules[2][0].to.x() == Approx(0.055));
  CHECK(m.link_capsules[2][2].radius == Approx(0.003));
  REQUIRE(m.palm_plates.size() == 2);
  CHECK(m.palm_plates[0].corners.size() == 6);
  CHECK(m.palm_plates[0].half_thickness == Approx(0.005));
  CHECK(m.lower[0][1] == Approx(5.0 * std::numbers::pi / 180));
  REQUIRE(hand.fingertip_cloud);
  CHECK(hand.fingertip_cloud->nodes.cols() > 100);
  CHECK(m.upper[4][2] == Approx(65.0 * std::numbers::pi / 180));
  // Eq. 5.4's direction: a positive abduction moves a fingertip towards −y of {H}, so the
  // ordering index ≤ middle ≤ … keeps neighbours apart.
  FingerKinematics index(m.fingers[1]);
  const double q0[3] = {0.0, 0.5, 0.5}, q1[3] = {0.2, 0.5, 0.5};
  REQUIRE(index.update(q0) == CycleStatus::Ok);
  const double y0 = index.tipPosition().y();
  REQUIRE(index.update(q1) == CycleStatus::Ok);
  CHECK(index.tipPosition().y() < y0 - 0.01);
}

TEST_CASE("the generic three-finger hand: straight and flexed fingertips by hand") {
  const auto hand = loadHandConfig(configPath("hands/generic_three_finger.yaml"));
  const HandModel& m = hand.model;
  REQUIRE(m.fingerCount() == 3);
  CHECK(m.jointCount() == 9);
  CHECK(m.abduction_order.empty());
  CHECK_FALSE(hand.fingertip_cloud);
  FingerKinematics a(m.fingers[0]);
  // Straight: 6 + 4.5 cm along the base's x axis, which is z of {H}, from (0.04, 0, 0).
  const double straight[3] = {0.0, 0.0, 0.0};
  REQUIRE(a.update(straight) == CycleStatus::Ok);
  CHECK((a.tipPosition() - Vector3(0.04, 0.0, 0.105)).norm() < 1e-12);
  // Flexion 1 by 90°: the finger lies flat, pointing at the wrist axis (−x of {H}).
  const double flexed[3] = {0.0, std::numbers::pi / 2, 0.0};
  REQUIRE(a.update(flexed) == CycleStatus::Ok);
  CHECK((a.tipPosition() - Vector3(0.04 - 0.105, 0.0, 0.0)).norm() < 1e-12);
  // Both flexions by 90°: the distal link points back down −z of {H}.
  const double hooked[3] = {0.0, std::numbers::pi / 2, std::numbers::pi / 2};
  REQUIRE(a.update(hooked) == CycleStatus::Ok);
  CHECK((a.tipPosition() - Vector3(0.04 - 0.06, 0.0, -0.045)).norm() < 1e-12);
  // The three fingers are 120° apart: finger b is finger a turned about z of {H}.
  FingerKinematics b(m.fingers[1]);
  REQUIRE(b.update(flexed) == CycleStatus::Ok);
  REQUIRE(a.update(flexed) == CycleStatus::Ok);
  const Vector3 turned =
      Eigen::AngleAxisd(2 * std::numbers::pi / 3, Vector3::UnitZ()) * a.tipPosition();
  CHECK((b.tipPosition() - turned).norm() < 1e-9);
  CHECK(handReach(m) > 0.1);
}

TEST_CASE("bad hand files fail naming the field") {
  using graspd::config::parseYaml;
  CHECK_THROWS_WITH(loadHandConfig("/nonexistent/hand.yaml"), Catch::Contains("cannot open"));
  HandModel m = loadHandConfig(configPath("hands/dlr_hit2.yaml")).model;
  m.abduction_order = {1, 1};
  CHECK_THROWS_WITH(validateHandModel(m), Catch::Contains("abduction.order"));
  m = loadHandConfig(configPath("hands/dlr_hit2.yaml")).model;
  m.link_capsules[0][0].radius = -1.0;
  CHECK_THROWS_WITH(validateHandModel(m), Catch::Contains("link_capsules.radius"));
  m = loadHandConfig(configPath("hands/dlr_hit2.yaml")).model;
  m.palm_plates[0].corners[2].x() = 0.01;  // 1 cm out of the plate's plane
  CHECK_THROWS_WITH(validateHandModel(m),
                    Catch::Contains("palm_plates[0].corners") && Catch::Contains("one plane"));
  m = loadHandConfig(configPath("hands/dlr_hit2.yaml")).model;
  std::swap(m.palm_plates[0].corners[1], m.palm_plates[0].corners[2]);  // a bow tie
  CHECK_THROWS_WITH(validateHandModel(m), Catch::Contains("convex polygon in order"));
  m = loadHandConfig(configPath("hands/dlr_hit2.yaml")).model;
  m.lower[2][1] = m.upper[2][1];
  CHECK_THROWS_WITH(validateHandModel(m), Catch::Contains("fingers[2].limits"));
}
