// `graspctl plan` and `graspctl robustness` through their library entry points: the seed
// scenario's plan carries every key the issue lists, the SVG has its three views, bad requests
// fail with the field named, and the robustness study reports its distributions.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "config/document_file.hpp"
#include "plan_command.hpp"
#include "plan_svg.hpp"
#include "planner_online/invalid_input.hpp"
#include "robustness_command.hpp"
#include "support/config_paths.hpp"
#include "support/scenario_text.hpp"

using namespace graspd::graspctl;
using namespace graspd::config;

using graspd::testing::configPath;

namespace {

std::string failure(const std::string& yaml) {
  try {
    parsePlanRequest(graspd::config::parseYaml(yaml, "request"), configPath("scenarios"));
  } catch (const graspd::planner::InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("graspctl plan: the seed scenario's plan carries every documented key") {
  std::ostringstream out, err;
  const int code = runPlan(configPath("scenarios/seed_cylinder.yaml"), out, err, {});
  INFO(err.str());
  REQUIRE(code == 0);
  const Json plan = Json::parse(out.str());
  for (const char* key :
       {"feasible", "joint_angles_deg", "wrist_pose", "contacts", "object", "friction",
        "cone_edges", "center", "torque_scale", "force_closure", "q_distance", "d_prime",
        "compatibility_index", "stage_times_s", "active_constraints", "constraint_residuals"}) {
    INFO(key);
    CHECK(plan.contains(key));
  }
  CHECK(plan["feasible"] == true);
  CHECK(plan["force_closure"] == true);
  CHECK(plan["d_prime"].get<double>() > 0.0);
  CHECK(plan["joint_angles_deg"].size() == 5);
  CHECK(plan["joint_angles_deg"]["thumb"].contains("flexion_2"));
  const auto& q = plan["wrist_pose"]["orientation"];
  CHECK(std::hypot(q[0].get<double>(), q[1].get<double>(), q[2].get<double>()) <= 1.0 + 1e-12);
  REQUIRE(plan["contacts"].size() == 5);
  // Contacts in the world frame, on the cylinder placed at (0.55, 0, 0.25) with its axis on z.
  for (const auto& c : plan["contacts"]) {
    const double x = c["position"][0].get<double>() - 0.55, y = c["position"][1].get<double>();
    const double z = c["position"][2].get<double>() - 0.25;
    const double side = std::hypot(x, y) - 0.0225, cap = std::abs(z) - 0.065;
    CHECK(std::min(std::abs(side), std::abs(cap)) < 1e-6);
    CHECK(c["deviated"].size() == 4);
  }
  CHECK(plan["object"]["shape"] == "cylinder");
  CHECK(plan["object"]["dimensions"]["radius"].get<double>() == 0.0225);
  CHECK(plan["constraint_residuals"]["fingertip_on_surface_m"].get<double>() <= 1e-6);
  CHECK(plan["stage_times_s"]["total"].get<double>() > 0.0);
}

TEST_CASE("graspctl plan: the table and the SVG drawing") {
  const PlanRequest request = readPlanRequest(configPath("scenarios/seed_cylinder.yaml"));
  const PlannedGrasp plan = planRequest(request);
  std::ostringstream table, svg;
  writePlanTable(request, plan, table);
  CHECK(table.str().find("thumb") != std::string::npos);
  CHECK(table.str().find("flexion_1 deg") != std::string::npos);
  writePlanSvg(request, plan, svg);
  const std::string s = svg.str();
  CHECK(s.rfind("<svg", 0) == 0);
  CHECK(s.find("</svg>") != std::string::npos);
  for (const char* view : {"top: x right, y up", "front: x right, z up", "side: y right, z up"})
    CHECK(s.find(view) != std::string::npos);
  // Five contacts and twenty deviated points in each of three views, plus one legend key each.
  const auto count = [&](const char* style) {
    std::size_t n = 0, pos = 0;
    while ((pos = s.find(style, pos)) != std::string::npos) ++n, ++pos;
    return n;
  };
  CHECK(count("fill:#d62728") == 3 * 5 + 1);
  CHECK(count("fill:#f39c12") == 3 * 5 * 4 + 1);
  // Two palm plates of the DLR/HIT II per view, plus the legend's key.
  CHECK(count("fill:#f2e3c9") == 3 * 2 + 1);
}

TEST_CASE("graspctl plan: bad requests are rejected naming the field") {
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("hand: ../hands/dlr_hit2.yaml", "hand: ../hands/nope.yaml")),
             Catch::Contains("hand: no hand model"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("radius: 0.0225", "radius: -0.0225")),
             Catch::Contains("object.dimensions.radius"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("friction: 0.3", "friction: 0")), Catch::Contains("friction"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("friction: 0.3", "friction: -0.2")),
             Catch::Contains("friction: must be"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("position: [0.55, 0.0, 0.25]", "position: [5.5, 0.0, 0.25]")),
             Catch::Contains("object.pose.position") && Catch::Contains("out of reach"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("cone_edges: 8", "cone_edge: 8")), Catch::Contains("cone_edge"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("shape: cylinder", "shape: torus")),
             Catch::Contains("object.shape"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("  seed: 1 ", "  starts: 0\n  seed: 1 ")),
             Catch::Contains("optimizer.starts"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("  seed: 1 ", "  threads: -1\n  seed: 1 ")),
             Catch::Contains("optimizer.threads"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("  seed: 1 ", "  time_budget_s: 0\n  seed: 1 ")),
             Catch::Contains("optimizer.time_budget_s"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("  seed: 1 ", "  rounds: 0\n  seed: 1 ")),
             Catch::Contains("optimizer.rounds"));
  CHECK_THAT(failure(graspd::testing::seedScenarioWith("friction: 0.3", "friction: 0.3\nseed: 4")),
             Catch::Contains("seed: is given twice"));
  // The short form: `seed` at the top level, optimizer.seed commented out.
  const std::string short_seed =
      "seed: 4\n" + graspd::testing::seedScenarioWith("optimizer:\n  seed: 1 ", "optimizer:\n  starts: 16\n  # ");
  CHECK(parsePlanRequest(graspd::config::parseYaml(short_seed, "request"), configPath("scenarios"))
            .settings.rng_seed == 4);
  std::ostringstream out, err;
  CHECK(runPlan("/nonexistent/request.yaml", out, err, {}) == 1);
  CHECK(err.str().find("cannot open") != std::string::npos);
}

TEST_CASE("graspctl plan: stage 2 off is no licence to claim a robust plan") {
  // 2 cm of deviation on the 2.25 cm cylinder: stage 1 is force closed, nothing is robust.
  std::string yaml = graspd::testing::seedScenarioWith("deviation_radius: 0.004", "deviation_radius: 0.02");
  const std::string hand = "hand: ../hands/dlr_hit2.yaml";
  yaml.replace(yaml.find(hand), hand.size(), "hand: " + configPath("hands/dlr_hit2.yaml"));
  yaml.replace(yaml.find("  seed: 1 "), 9, "  stage2: false\n  rounds: 2\n  seed: 1 ");
  const std::string path = "plan_stage1_only.yaml";
  std::ofstream(path) << yaml;
  std::ostringstream out, err;
  CHECK(runPlan(path, out, err, {}) == 3);
  const Json plan = Json::parse(out.str());
  CHECK(plan["feasible"] == false);
  CHECK(plan["robust"] == false);
  CHECK(plan["force_closure"] == true);
  CHECK(plan["failed_constraint"] == "deviated_contacts");
  CHECK(plan["d_prime"].get<double>() <= 0.0);
  CHECK_THAT(plan["failure"].get<std::string>(), Catch::Contains("stage 2 is off"));
  std::remove(path.c_str());
}

TEST_CASE("graspctl robustness: the plan, stage 1 alone and the closing posture") {
  RobustnessOptions options;
  options.samples = 500;
  std::ostringstream out, err;
  REQUIRE(runRobustness(configPath("scenarios/seed_cylinder.yaml"), out, err, options) == 0);
  const Json doc = Json::parse(out.str());
  CHECK(doc["plan_feasible"] == true);
  CHECK(doc["samples"] == 500);
  CHECK(doc["joint_error_deg"].get<double>() == Approx(1.5));
  CHECK(doc["friction"]["lowest"].get<double>() == Approx(0.2));
  const auto& postures = doc["postures"];
  for (const char* name : {"stage2", "stage1_only", "closing"}) REQUIRE(postures.contains(name));
  const auto& s2 = postures["stage2"];
  CHECK(s2["probability_force_closed"].get<double>() > 0.99);
  CHECK(s2["q_distance"]["min"].get<double>() <= s2["q_distance"]["median"].get<double>());
  CHECK(s2["q_distance"]["median"].get<double>() <= s2["q_distance"]["max"].get<double>());
  CHECK(postures["closing"]["probability_force_closed"].get<double>() <
        s2["probability_force_closed"].get<double>());
}

TEST_CASE("graspctl robustness refuses a study past its bound of samples before planning") {
  RobustnessOptions options;
  options.samples = 50'000'000;  // 8 GB of draws
  std::ostringstream out, err;
  CHECK(runRobustness(configPath("scenarios/seed_cylinder.yaml"), out, err, options) == 2);
  CHECK_THAT(err.str(), Catch::Equals("graspctl robustness: --samples: expected 1 … 1000000, got 50000000\n"));
  CHECK(out.str().empty());
  // The request is not even read: a missing file gives the same answer.
  std::ostringstream err2;
  CHECK(runRobustness("/nonexistent.yaml", out, err2, options) == 2);
  CHECK_THAT(err2.str(), Catch::StartsWith("graspctl robustness: --samples:"));
}
