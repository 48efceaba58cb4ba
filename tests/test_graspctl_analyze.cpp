// `graspctl analyze`: the documented document format in and out, and clear errors.
#include <catch2/catch.hpp>

#include <sstream>

#include "support/command_runner.hpp"

#include "analyze_command.hpp"

using graspd::graspctl::Json;
using graspd::graspctl::runAnalyze;

namespace {

using Run = graspd::testing::CommandRun;

Run analyze(const std::string& document) {
  return graspd::testing::runOnDocument([](std::istream& in, std::ostream& out,
                                           std::ostream& err) { return runAnalyze(in, out, err); },
                                        document);
}

const char* kFourFingers = R"({
  "contacts": [
    {"position": [0.0225, 0, 0], "normal": [-1, 0, 0]},
    {"position": [-0.0225, 0, 0.02], "normal": [1, 0, 0]},
    {"position": [-0.0225, 0, -0.02], "normal": [1, 0, 0]},
    {"position": [0, 0.0225, 0.01], "normal": [0, -1, 0]}
  ],
  "friction": 0.3,
  "resist": [0, 0, -0.981, 0, 0, 0]
})";

}  // namespace

TEST_CASE("analyze writes every documented key with consistent values") {
  const Run run = analyze(kFourFingers);
  REQUIRE(run.code == 0);
  const Json& o = run.output;
  for (const char* key : {"force_closure", "epsilon", "volume", "q_distance", "q_distance_gradient",
                          "sigma_min_G", "rank_G", "min_normal_force_sum", "primitive_wrenches"}) {
    INFO(key);
    REQUIRE(o.contains(key));
  }
  REQUIRE(o["force_closure"] == true);
  REQUIRE(o["rank_G"] == 6);
  REQUIRE(o["epsilon"].get<double>() > 0.0);
  REQUIRE(o["q_distance"].get<double>() < 0.0);
  REQUIRE(o["q_distance_gradient"].size() == 4);
  REQUIRE(o["primitive_wrenches"].size() == 4 * 8);  // default 8 edges
  REQUIRE(o["primitive_wrenches"][0].size() == 6);
  // Defaults are echoed.
  REQUIRE(o["cone_edges"] == 8);
  REQUIRE(o["contact_model"] == "hard_finger");
  REQUIRE(o["edge_normalization"] == "unit_normal");
  // Weight 0.981 N held by friction μ = 0.3 along a cone edge: Σ f_n = 0.981 / 0.3.
  REQUIRE(o["min_normal_force_sum"].get<double>() == Approx(0.981 / 0.3).epsilon(1e-9));
  // Ferrari–Canny brackets the simplex Q-distance: ε ≤ |d_Q⁻| ≤ 6ε.
  const double eps = o["epsilon"], dq = o["q_distance"];
  REQUIRE(eps <= -dq);
  REQUIRE(-dq <= 6 * eps);
}

TEST_CASE("analyze of an open grasp reports d_Q plus, zero epsilon and a per-contact gradient") {
  const Run run = analyze(R"({"contacts": [
      {"position": [0.03, 0, 0], "normal": [-1, 0, 0]},
      {"position": [0.026, 0.015, 0], "normal": [-0.866, -0.5, 0]},
      {"position": [0.026, -0.015, 0.001], "normal": [-0.866, 0.5, 0]}],
    "friction": 0.1, "cone_edges": 6, "torque_scale": 0.03})");
  REQUIRE(run.code == 0);
  REQUIRE(run.output["force_closure"] == false);
  REQUIRE(run.output["epsilon"] == 0.0);
  REQUIRE(run.output["q_distance"].get<double>() > 0.0);
  REQUIRE(run.output["q_distance_kind"] == "plus");
  REQUIRE(run.output["torque_scale"] == 0.03);
  const Json& gradient = run.output["q_distance_gradient"];
  REQUIRE(gradient.size() == 3);
  if (run.output["q_distance_differentiability"] == "differentiable") {
    REQUIRE(gradient[0].size() == 3);
  } else {
    REQUIRE(gradient[0].is_null());
  }
  REQUIRE_FALSE(run.output.contains("min_normal_force_sum"));  // only with "resist"
}

TEST_CASE("analyze rejects bad documents with one line naming the field") {
  struct Case {
    const char* document;
    const char* fragment;
  };
  const Case cases[] = {
      {"not json", "input: not valid JSON"},
      {"[1, 2]", "input: must be a JSON object"},
      {R"({"friction": 0.5})", "contacts: is required"},
      {R"({"contacts": []})", "friction: is required"},
      {R"({"contacts": [], "friction": 0.5})", "contacts: hard_finger contacts need at least 3"},
      {R"({"contacts": [{"position": [0,0], "normal": [1,0,0]}], "friction": 0.5})",
       "contacts[0].position: must be an array of 3"},
      {R"({"contacts": [{"position": [0,0,0]}], "friction": 0.5})",
       "contacts[0].normal: is required"},
      {R"({"contacts": [{"position": [0,0,0], "normal": [0,0,0]},{"position": [1,0,0], "normal": [1,0,0]},{"position": [0,1,0], "normal": [1,0,0]}], "friction": 0.5})",
       "contacts[0].normal: must be a non-zero vector"},
      {R"({"contacts": [], "friction": "high"})", "friction: must be a number"},
      {R"({"contacts": [], "fricton": 0.5})", "fricton: unknown key"},
      {R"({"contacts": [{"position": [0.03,0,0], "normal": [-1,0,0]},{"position": [-0.03,0,0], "normal": [1,0,0]},{"position": [0,0.03,0], "normal": [0,-1,0]}], "friction": 0})",
       "friction: friction coefficient must be a finite number > 0"},
      {R"({"contacts": [{"position": [0.03,0,0], "normal": [-1,0,0]},{"position": [-0.03,0,0], "normal": [1,0,0]},{"position": [0,0.03,0], "normal": [0,-1,0]}], "friction": 0.5, "cone_edges": 2})",
       "cone_edges: a linearised friction cone needs at least 3 edges"},
      {R"({"contacts": [], "friction": 0.5, "contact_model": "sticky"})",
       "contact_model: must be one of"},
      {R"({"contacts": [], "friction": 0.5, "q_set": [[1,0,0,0,0,0]]})",
       "q_set: needs at least 7 vertices"},
      {R"({"contacts": [], "friction": 0.5, "q_set": [[1,1,1,1,1,1],[2,1,1,1,1,1],[1,2,1,1,1,1],[1,1,2,1,1,1],[1,1,1,2,1,1],[1,1,1,1,2,1],[1,1,1,1,1,2]]})",
       "q_set: the origin must lie in the interior"},
      {R"({"contacts": [], "friction": 0.5, "resist": [0,0,1]})", "resist: must be an array of 6"},
      {R"({"contacts": [{"position": [0.03,0,0], "normal": [-1,0,0]},{"position": [-0.03,0,0], "normal": [1,0,0]},{"position": [0,0.03,0], "normal": [0,-1,0]}], "friction": 0.5, "contact_model": "soft_finger"})",
       "torsion: soft_finger contacts need"},
      {R"({"contacts": [{"position": [1e999,0,0], "normal": [-1,0,0]}], "friction": 0.5})",
       "input: not valid JSON"},
  };
  for (const Case& c : cases) {
    INFO(c.document);
    const Run run = analyze(c.document);
    REQUIRE(run.code == 1);
    REQUIRE_THAT(run.error, Catch::StartsWith("graspctl analyze: ") && Catch::Contains(c.fragment));
    REQUIRE(std::count(run.error.begin(), run.error.end(), '\n') == 1);
  }
}
