// `graspctl forces`: the documented document format, answers and errors.
#include <catch2/catch.hpp>

#include <sstream>

#include "support/command_runner.hpp"

#include "forces_command.hpp"

using graspd::graspctl::Json;
using graspd::graspctl::runForces;

namespace {

using Run = graspd::testing::CommandRun;

Run forces(const std::string& document) {
  return graspd::testing::runOnDocument([](std::istream& in, std::ostream& out,
                                           std::ostream& err) { return runForces(in, out, err); },
                                        document);
}

std::string pinch(double torque_limit, const std::string& extra = "") {
  const std::string jac =
      R"("jacobian": [[0.05, 0, 0], [0, 0.05, 0], [0, 0, 0.05]], "torque_limits": [)" +
      std::to_string(torque_limit) + "," + std::to_string(torque_limit) + "," +
      std::to_string(torque_limit) + "]";
  return R"({"contacts": [
      {"position": [0.03, 0, 0], "normal": [-1, 0, 0], )" +
         jac + R"(},
      {"position": [-0.03, 0, 0], "normal": [1, 0, 0], )" +
         jac + R"(},
      {"position": [0, 0.03, 0], "normal": [0, -1, 0], )" +
         jac + R"(}],
    "center_of_mass": [0, 0, 0],
    "wrenches": [[0, 0, -0.981, 0, 0, 0], [0, 0, -0.981, 0.00981, 0, 0]],
    "friction": 0.5, "cone_edges": 8, "contact_uncertainty": 0.002, "curvature_radius": 0.03)" +
         extra + "}";
}

}  // namespace

TEST_CASE("forces writes the documented keys and a passing verification") {
  const Run run = forces(pinch(1.0));
  REQUIRE(run.code == 0);
  const Json& o = run.output;
  REQUIRE(o["feasible"] == true);
  for (const char* key :
       {"reduced_friction", "sum_normal_force", "internal_force", "per_wrench", "solve_time_us"}) {
    INFO(key);
    REQUIRE(o.contains(key));
  }
  REQUIRE(o["per_wrench"].size() == 2);
  const Json& w = o["per_wrench"][1];
  REQUIRE(w["forces"].size() == 3);
  REQUIRE(w["forces"][0].size() == 3);
  REQUIRE(w["torques"].size() == 3);
  REQUIRE(w["force_margins"].size() == 3);
  REQUIRE(w["torque_margins"][2].size() == 3);
  REQUIRE(o["verification"]["passed"] == true);
  // Equilibrium from outside: the forces balance wrench 1 (weight plus a torque about x).
  double fz = 0.0, mx = 0.0;
  const double py[3] = {0, 0, 0.03};
  for (int i = 0; i < 3; ++i) {
    fz += w["forces"][i][2].get<double>();
    mx += py[i] * w["forces"][i][2].get<double>() - 0.0 * w["forces"][i][1].get<double>();
  }
  REQUIRE(fz == Approx(0.981).epsilon(1e-9));
  REQUIRE(mx + 0.00981 == Approx(0.0).margin(1e-9));
  // μ′ = tan(atan 0.5 − 2 asin(0.002 / 0.06)).
  REQUIRE(o["reduced_friction"].get<double>() ==
          Approx(std::tan(std::atan(0.5) - 2 * std::asin(0.002 / 0.06))));
}

TEST_CASE("forces explains an infeasible problem") {
  const Run run = forces(pinch(0.01));
  REQUIRE(run.code == 0);  // infeasibility is an answer, not an error
  REQUIRE(run.output["feasible"] == false);
  REQUIRE(run.output["status"] == "infeasible");
  REQUIRE_THAT(run.output["reason"].get<std::string>(), Catch::Contains("torque limit"));
  REQUIRE(run.output["conflicting_constraints"].size() > 0);
  REQUIRE(run.output["conflicting_constraints"][0].contains("wrench"));
}

TEST_CASE("forces rejects bad documents naming the field") {
  struct Case {
    std::string document;
    const char* fragment;
  };
  const Case cases[] = {
      {"{", "input: not valid JSON"},
      {R"({"wrenches": [], "friction": 0.3})", "contacts: is required"},
      {pinch(1.0, R"(, "frction": 1)"), "frction: unknown key"},
      {R"({"contacts": [{"position": [0,0,0], "normal": [1,0,0], "jacobian": [[1,0],[0,1]], "torque_limits": [1,1]}], "wrenches": [[0,0,0,0,0,0]], "friction": 0.3})",
       "contacts[0].jacobian: must have 3 rows"},
      {R"({"contacts": [{"position": [0,0,0], "normal": [1,0,0], "jacobian": [[1,0],[0,1],[0]], "torque_limits": [1,1]}], "wrenches": [[0,0,0,0,0,0]], "friction": 0.3})",
       "contacts[0].jacobian[2]: must have one entry per joint"},
      {pinch(-1.0), "contacts[0].torque_limits: must be finite and > 0"},
      {pinch(1.0, R"(, "cone_edges": 2)"), "cone_edges"},
  };
  for (const Case& c : cases) {
    INFO(c.document);
    const Run run = forces(c.document);
    REQUIRE(run.code == 1);
    REQUIRE_THAT(run.error, Catch::StartsWith("graspctl forces: ") && Catch::Contains(c.fragment));
  }
}
