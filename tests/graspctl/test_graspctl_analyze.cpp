// `graspctl analyze`: the documented document format in and out, and clear errors.
#include <catch2/catch.hpp>

#include <sstream>

#include "support/command_runner.hpp"

#include "analyze_command.hpp"
#include "planner/q_distance_reference.hpp"
#include "planner/q_set.hpp"

using graspd::graspctl::Json;
using graspd::graspctl::runAnalyze;
using graspd::planner::Matrix6X;
using graspd::planner::QSet;
using graspd::planner::referenceQDistancePlus;
using graspd::planner::Vector6;

namespace {

using Run = graspd::testing::CommandRun;

Run analyze(const std::string& document) {
  return graspd::testing::runOnDocument([](std::istream& in, std::ostream& out,
                                           std::ostream& err) { return runAnalyze(in, out, err); },
                                        document);
}

constexpr const char* kFourFingers = R"({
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
  // This grasp's d_Q⁺ optimum is non-degenerate: a gradient per contact, nothing undefined.
  REQUIRE(run.output["q_distance_differentiability"] == "differentiable");
  for (const auto& g : gradient) REQUIRE(g.size() == 3);
  REQUIRE(run.output["not_defined"].empty());
  REQUIRE_FALSE(run.output.contains("min_normal_force_sum"));  // only with "resist"
}

TEST_CASE("a pinch and a single finger are analysed, not refused: d_Q plus against GLPK") {
  // Two fingers: G has rank 5 (no torque about the line through the contacts), the hull of
  // the 16 wrenches is flat, and d_Q⁺ says how far the pinch is from closure. The line
  // between the contacts leaves the cones (19° off the normals, atan 0.1 = 5.7°), so the
  // fingers cannot even squeeze: the origin is outside co(W) and d_Q⁺ > 0.
  const char* pinch = R"({"contacts": [
      {"position": [0.03, 0.01, 0], "normal": [-1, 0, 0]},
      {"position": [-0.03, -0.01, 0.005], "normal": [1, 0, 0]}],
    "friction": 0.1, "torque_scale": 0.03})";
  const Run run = analyze(pinch);
  INFO(run.error);
  REQUIRE(run.code == 0);
  const Json& o = run.output;
  CHECK(o["force_closure"] == false);
  CHECK(o["force_closure_checks"]["rank_lp"] == false);
  CHECK(o["force_closure_checks"]["hull"] == false);
  CHECK(o["epsilon"] == 0.0);
  CHECK(o["volume"] == 0.0);
  CHECK(o["hull_full_dimensional"] == false);
  CHECK(o["rank_G"] == 5);
  CHECK(o["sigma_min_G"].get<double>() < 1e-12);  // G is 6 × 6 of rank 5
  CHECK(o["q_distance_kind"] == "plus");
  // The oracle: the same d_Q⁺ LP solved by GLPK on the wrenches graspctl reports.
  Matrix6X w(6, o["primitive_wrenches"].size());
  for (std::size_t j = 0; j < o["primitive_wrenches"].size(); ++j)
    for (int r = 0; r < 6; ++r) w(r, j) = o["primitive_wrenches"][j][r].get<double>();
  const double oracle =
      referenceQDistancePlus(w, QSet::regularSimplex().vertices(), Vector6::Zero());
  CHECK(o["q_distance"].get<double>() > 0.0);
  CHECK(o["q_distance"].get<double>() == Approx(oracle).epsilon(1e-9));
  // The gradient, where d_Q⁺ is differentiable, matches central differences of the value.
  REQUIRE(o["q_distance_differentiability"] == "differentiable");
  CHECK_FALSE(o["not_defined"].contains("q_distance_gradient"));
  const double h = 1e-6;
  for (int contact = 0; contact < 2; ++contact) {
    for (int axis = 0; axis < 3; ++axis) {
      Json moved = Json::parse(pinch);
      double values[2];
      for (int side = 0; side < 2; ++side) {
        Json doc = moved;
        doc["contacts"][contact]["position"][axis] =
            doc["contacts"][contact]["position"][axis].get<double>() + (side ? h : -h);
        values[side] = analyze(doc.dump()).output["q_distance"].get<double>();
      }
      INFO("contact " << contact << " axis " << axis);
      CHECK(o["q_distance_gradient"][contact][axis].get<double>() ==
            Approx((values[1] - values[0]) / (2 * h)).margin(1e-5));
    }
  }

  // One finger: G = [I; S(p − c)/ρ] is 6 × 3 of rank 3 (GᵀG = I + SᵀS/ρ² ≥ I), so it cannot
  // span wrench space: the sixth singular value, σ_min, is 0.
  // It pushes the object along −x only, so a push along −x cannot be resisted: the measure is
  // null and says why.
  const Run one = analyze(R"({"contacts": [{"position": [0.02, 0.01, 0], "normal": [-1, 0, 0]}],
                              "friction": 0.4, "torque_scale": 0.05,
                              "resist": [-1, 0, 0, 0, 0, 0]})");
  INFO(one.error);
  REQUIRE(one.code == 0);
  CHECK(one.output["force_closure"] == false);
  CHECK(one.output["rank_G"] == 3);
  CHECK(one.output["sigma_min_G"].get<double>() == 0.0);
  CHECK(one.output["epsilon"] == 0.0);
  CHECK(one.output["volume"] == 0.0);
  CHECK(one.output["hull_facets"] == 0);
  CHECK(one.output["q_distance"].get<double>() > 0.0);
  CHECK(one.output["min_normal_force_sum"].is_null());
  CHECK_THAT(one.output["not_defined"]["min_normal_force_sum"].get<std::string>(),
             Catch::Contains("balance"));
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
      {R"({"contacts": [], "friction": 0.5})", "contacts: needs at least one contact"},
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
