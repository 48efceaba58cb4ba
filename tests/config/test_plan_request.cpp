// Plan-request validation lives in one place (config/plan_request.hpp): graspctl and graspd
// answer the same bad request with the same message. The test runs the real graspctl binary on
// bad requests written to files and compares its error line with what the library function
// graspd's goal intake calls (config::readPlanRequest / parsePlanRequest) throws for the same
// file — character for character. It also checks the typed object description, and that a force
// problem written as a document (as graspd records it) reads back exactly.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <variant>

#include "config/force_problem_document.hpp"
#include "config/plan_request.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"
#include "support/scenario_text.hpp"

using namespace graspd::config;
using graspd::testing::configPath;

namespace {

// The seed scenario with one line changed, written next to the scenarios (its hand path is
// relative to that folder).
std::string badRequestFile(const std::string& name, const std::string& replace,
                           const std::string& by) {
  const std::string s = graspd::testing::seedScenarioWith(replace, by);
  const auto dir = std::filesystem::temp_directory_path() / "graspd_test_plan_request";
  std::filesystem::create_directories(dir / "scenarios");
  std::filesystem::copy(
      configPath("hands"), dir / "hands",
      std::filesystem::copy_options::overwrite_existing | std::filesystem::copy_options::recursive);
  const auto path = dir / "scenarios" / (name + ".yaml");
  std::ofstream(path) << s;
  return path.string();
}

// graspctl's standard error for `graspctl plan FILE`, and its exit code.
std::pair<std::string, int> graspctlError(const std::string& file) {
  const std::string command = std::string(GRASPCTL_BINARY) + " plan " + file + " 2>&1 >/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  REQUIRE(pipe);
  std::string err;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) err += buffer.data();
  const int status = pclose(pipe.release());
  return {err, WEXITSTATUS(status)};
}

std::string libraryError(const std::string& file) {
  try {
    readPlanRequest(file);
  } catch (const graspd::online::InvalidInput& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("graspctl and the library reject a bad request with the same message") {
  struct Case {
    const char* name;
    const char* replace;
    const char* by;
    const char* field;
  };
  const Case cases[] = {
      {"negative_radius", "radius: 0.0225", "radius: -0.01", "object.dimensions.radius"},
      {"unknown_shape", "shape: cylinder", "shape: torus", "object.shape"},
      {"nan_friction", "friction: 0.3", "friction: .nan", "friction"},
      {"typo_key", "cone_edges: 8", "cone_edge: 8", "cone_edge"},
      {"out_of_reach", "position: [0.55, 0.0, 0.25]", "position: [5.0, 0.0, 0.25]",
       "object.pose.position"},
      {"bad_seed", "seed: 1 ", "seed: -4 ", "optimizer.seed"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string file = badRequestFile(c.name, c.replace, c.by);
    const std::string message = libraryError(file);
    CHECK_THAT(message, Catch::StartsWith(std::string(c.field) + ":"));
    const auto [err, code] = graspctlError(file);
    CHECK(code == 1);
    CHECK(err == "graspctl plan: " + message + "\n");
  }
}

TEST_CASE("the object description is typed by shape and written back as given") {
  const Json objects = Json::parse(R"([
    {"shape": "sphere", "dimensions": {"radius": 0.03}},
    {"shape": "cylinder", "dimensions": {"radius": 0.0225, "height": 0.13}},
    {"shape": "box", "dimensions": {"size": [0.04, 0.06, 0.1]}},
    {"shape": "ellipsoid", "dimensions": {"semi_axes": [0.03, 0.04, 0.05]}}
  ])");
  // Bounding radii worked by hand: the sphere's r; the cylinder's √(r² + (h/2)²); the box's
  // half diagonal; the ellipsoid's largest semi-axis.
  const double expected_radius[] = {0.03, std::hypot(0.0225, 0.065),
                                    0.5 * std::sqrt(0.04 * 0.04 + 0.06 * 0.06 + 0.1 * 0.1), 0.05};
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const ObjectRequest o = parseObjectRequest(objects[k]);
    CHECK(o.dimensions.index() == k);  // the variant's alternative follows the shape
    CHECK(o.shape() == objects[k]["shape"].get<std::string>());
    CHECK(dimensionsJson(o.dimensions) == objects[k]["dimensions"]);
    CHECK(o.model->boundingRadius() == Approx(expected_radius[k]).epsilon(1e-12));
    CHECK(o.pose.isApprox(Eigen::Isometry3d::Identity()));
  }
  const ObjectRequest parsed = parseObjectRequest(objects[1]);
  const auto& cylinder = std::get<CylinderDimensions>(parsed.dimensions);
  CHECK(cylinder.radius == 0.0225);
  CHECK(cylinder.height == 0.13);
}

TEST_CASE("an object entry names the field it rejects") {
  auto failure = [](const char* text) {
    try {
      parseObjectRequest(Json::parse(text));
    } catch (const graspd::online::InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  CHECK_THAT(failure(R"({"shape": "box", "dimensions": {"size": [0.1, 0, 0.1]}})"),
             Catch::StartsWith("object.dimensions.size: every entry must be > 0"));
  CHECK_THAT(failure(R"({"shape": "sphere", "dimensions": {"radius": 0.1, "height": 1}})"),
             Catch::StartsWith("object.dimensions.height"));
  CHECK_THAT(failure(R"({"shape": "sphere"})"),
             Catch::StartsWith("object.dimensions: is required"));
  CHECK_THAT(failure(R"({"shape": "sphere", "dimensions": {"radius": 0.1},
                         "pose": {"orientation": [0, 0, 0, 0]}})"),
             Catch::StartsWith("object.pose.orientation: must be a non-zero quaternion"));
}

TEST_CASE("a force problem written as a document and read back is the same problem") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  graspd::online::RobustForceProblem p;
  for (int i = 0; i < 4; ++i) {
    graspd::online::FingerContact c;
    c.position = 0.05 * graspd::online::Vector3(u(rng), u(rng), u(rng));
    c.normal = graspd::online::Vector3(u(rng), u(rng), u(rng)).normalized();
    c.jacobian = Eigen::Matrix3Xd::NullaryExpr(3, 2 + i % 2, [&] { return 0.1 * u(rng); });
    c.torque_limits = Eigen::VectorXd::NullaryExpr(2 + i % 2, [&] { return 0.5 + std::abs(u(rng)); });
    p.contacts.push_back(c);
  }
  p.center_of_mass = graspd::online::Vector3(0.01, -0.02, 0.03);
  p.wrenches = graspd::online::Matrix6X::NullaryExpr(6, 5, [&] { return u(rng); });
  p.friction = 0.37;
  p.cone_edges = 6;
  p.contact_uncertainty = 0.0015;
  p.curvature_radius = 0.0225;
  // Through text, as a record on disk is read by `graspctl forces`.
  const auto text = graspd::config::forceProblemJson(p).dump();
  const auto q = graspd::config::parseForceProblem(graspd::config::Json::parse(text));
  REQUIRE(q.contacts.size() == p.contacts.size());
  for (std::size_t i = 0; i < p.contacts.size(); ++i) {
    CHECK(q.contacts[i].position == p.contacts[i].position);
    CHECK(q.contacts[i].normal.isApprox(p.contacts[i].normal, 1e-15));  // normalised again on reading
    CHECK(q.contacts[i].jacobian == p.contacts[i].jacobian);
    CHECK(q.contacts[i].torque_limits == p.contacts[i].torque_limits);
  }
  CHECK(q.center_of_mass == p.center_of_mass);
  CHECK(q.wrenches == p.wrenches);
  CHECK(q.friction == p.friction);
  CHECK(q.cone_edges == p.cone_edges);
  CHECK(q.contact_uncertainty == p.contact_uncertainty);
  CHECK(q.curvature_radius == p.curvature_radius);
}

TEST_CASE("a request naming the hand file graspd loaded takes that hand, without reading the file again") {
  // A copy of the hands with the seed scenario beside them (its hand path is relative).
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "graspd_test_loaded_hand";
  fs::remove_all(dir);
  fs::create_directories(dir / "scenarios");
  fs::copy(configPath("hands"), dir / "hands", fs::copy_options::recursive);
  const std::string hand_file = (dir / "hands" / "dlr_hit2.yaml").string();
  const HandConfig loaded = loadHandConfig(hand_file);
  std::stringstream seed;
  seed << std::ifstream(configPath("scenarios/seed_cylinder.yaml")).rdbuf();
  const std::string base_dir = (dir / "scenarios").string();
  // The file then broken on disk: read again, it fails.
  std::ofstream(hand_file) << "fingers: [";
  CHECK_THROWS(parsePlanRequestText(seed.str(), "seed", base_dir));
  // Named by another spelling of the same file, the loaded hand is taken as it is.
  const std::string other_spelling = (dir / "scenarios" / ".." / "hands" / "dlr_hit2.yaml").string();
  const PlanRequest r = parsePlanRequestText(seed.str(), "seed", base_dir, {other_spelling, &loaded});
  CHECK(fs::equivalent(r.hand_path, hand_file));
  CHECK(r.hand.model.finger_names == loaded.model.finger_names);
  CHECK(r.hand.model.jointCount() == 15);
  CHECK(r.hand.model.lower == loaded.model.lower);
  CHECK(r.hand.model.upper == loaded.model.upper);
  CHECK(r.hand.joints.size() == loaded.joints.size());
  // A loaded hand of another file changes nothing: the request's own file is read (and fails).
  const HandConfig three = loadHandConfig((dir / "hands" / "generic_three_finger.yaml").string());
  CHECK_THROWS(parsePlanRequestText(seed.str(), "seed", base_dir, {(dir / "hands" / "generic_three_finger.yaml").string(), &three}));
  fs::remove_all(dir);
}
