// Robust force optimisation at the seed's size: 5 contacts, 8-edge cones, 4 task states × 27
// centre-of-mass samples = 108 external wrenches, 3 joints per finger. Targets: the cold solve's
// median < 30 µs and at least 7 × faster than GLPK on the identical reduced LP in the same run
// (issue 23; < 200 µs before).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "planner/glpk_lp.hpp"
#include "planner_online/external_wrench_set.hpp"
#include "planner_online/force_optimizer.hpp"
#include "planner_online/force_verification.hpp"
#include "seed_grasps.hpp"

using namespace graspd::planner;

namespace {

// The five-finger cylinder contacts with finger-like Jacobians: three revolute joints per
// finger at 25, 50 and 105 mm behind the fingertip, axes perpendicular to the finger. The
// seed's own δp_max = 1 cm makes μ′ < 0 on its 2.25 cm cylinder (see docs/graspctl-forces.md),
// so the benchmark uses δp = 0.5 mm, which is feasible with 5 N·m joints: the LP's size, which
// is what the time depends on, is the seed's.
RobustForceProblem seedForceProblem() {
  RobustForceProblem p;
  for (const auto& c : graspd::bench::seedCylinderContacts()) {
    FingerContact f;
    f.position = c.position;
    f.normal = c.normal;
    const Vector3 outward = -c.normal;
    const Vector3 axis = Vector3::UnitZ().cross(outward).normalized();
    f.jacobian.resize(3, 3);
    const double behind[3] = {0.105, 0.05, 0.025};
    for (int k = 0; k < 3; ++k) {
      const Vector3 joint_axis = k == 0 ? Vector3::UnitZ() : axis;
      const Vector3 origin = c.position + behind[k] * outward + Vector3(0, 0, 0.01 * k);
      f.jacobian.col(k) = joint_axis.cross(c.position - origin);
    }
    f.torque_limits = Eigen::Vector3d(5.0, 5.0, 3.0);
    p.contacts.push_back(f);
  }
  p.friction = 0.3;
  p.cone_edges = 8;
  p.contact_uncertainty = 0.0005;
  p.curvature_radius = 0.0225;
  std::vector<Vector3> states;
  for (const double deg : {0.0, 30.0, 60.0, 90.0}) {
    const double a = deg * std::numbers::pi / 180.0;
    states.push_back(9.81 * Vector3(-std::sin(a), 0.0, -std::cos(a)));
  }
  p.wrenches = weightWrenches(0.1, states, centerOfMassSamples(0.03, 3));
  return p;
}

const RobustForceProblem& problem() {
  static const RobustForceProblem p = seedForceProblem();
  return p;
}

void BM_ForceOptimizer_Cold(benchmark::State& state) {
  for (auto _ : state) {
    ForceOptimizer optimizer;
    benchmark::DoNotOptimize(optimizer.solve(problem()).sum_normal_force);
  }
  ForceOptimizer optimizer;
  const RobustForceResult r = optimizer.solve(problem());
  state.counters["feasible"] = r.feasible();
  state.counters["sum_fn_N"] = r.sum_normal_force;
  state.counters["pivots"] = r.lp_iterations;
  state.counters["wrenches"] = static_cast<double>(problem().wrenches.cols());
}

void BM_ForceOptimizer_Warm(benchmark::State& state) {
  ForceOptimizer optimizer;
  RobustForceProblem p = problem();
  optimizer.solve(p);
  int cycle = 0;
  RobustForceResult r;
  for (auto _ : state) {
    // Consecutive cycles: the contacts creep by a fraction of a millimetre.
    p.contacts[cycle % 5].position.z() += (cycle % 2 ? -1e-4 : 1e-4);
    r = optimizer.solve(p);
    benchmark::DoNotOptimize(r.sum_normal_force);
    ++cycle;
  }
  state.counters["pivots"] = r.lp_iterations;
}

void BM_ForceVerification(benchmark::State& state) {
  ForceOptimizer optimizer;
  const RobustForceResult r = optimizer.solve(problem());
  for (auto _ : state) benchmark::DoNotOptimize(verifyForces(problem(), r).passed());
}

// Baseline: the identical reduced LP (min cᵀλ, Aλ ≥ b) handed to GLPK; formulation excluded.
void BM_ReducedLp_Glpk(benchmark::State& state) {
  const RobustForceLp lp = formulateRobustForceLp(problem());
  GeneralLp general =
      GeneralLp::zeros(static_cast<int>(lp.a.rows()), static_cast<int>(lp.a.cols()));
  general.a = lp.a;
  general.row_lower = lp.b;
  general.row_upper.setConstant(std::numeric_limits<double>::infinity());
  general.col_lower.setConstant(-std::numeric_limits<double>::infinity());
  general.cost = lp.c;
  for (auto _ : state) benchmark::DoNotOptimize(solveWithGlpk(general).objective);
  state.counters["rows"] = static_cast<double>(lp.a.rows());
}

// The formulation alone (G⁺, E, margins, worst wrench per row), shared by both solvers.
void BM_Formulation(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(formulateRobustForceLp(problem()).b.sum());
}

}  // namespace

BENCHMARK(BM_ForceOptimizer_Cold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForceOptimizer_Warm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Formulation)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReducedLp_Glpk)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForceVerification)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
