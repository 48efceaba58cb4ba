// Grasp-analysis benchmarks at the seed's size (5 contacts × 8 edges = 40 primitive wrenches,
// 7-vertex Q). Targets (issue: foundation): d_Q⁻ with gradient < 50 µs, ε < 1 ms, medians.
// GLPK runs the identical Q-distance LPs as the baseline.
#include <benchmark/benchmark.h>

#include "planner/deviated_quality.hpp"
#include "planner/force_closure.hpp"
#include "planner/grasp_analysis.hpp"
#include "planner/independent_contact_regions.hpp"
#include "planner/q_distance_reference.hpp"
#include "planner/wrench_hull.hpp"
#include "seed_grasps.hpp"

using namespace graspd::planner;
using namespace graspd::bench;

namespace {

const Matrix6X& seedWrenches() {
  static const Matrix6X w = buildPrimitiveWrenches(seedCylinderContacts(), seedOptions()).wrenches;
  return w;
}

const Matrix6X& genericWrenches() {
  static const Matrix6X w =
      buildPrimitiveWrenches(differentiableFiveContactGrasp(), seedOptions()).wrenches;
  return w;
}

void BM_Epsilon(benchmark::State& state, const Matrix6X& w) {
  for (auto _ : state) benchmark::DoNotOptimize(ferrariCannyEpsilon(w));
  state.counters["epsilon"] = ferrariCannyEpsilon(w);
}

// Baseline: the full qhull hull (exact, with merged facets and volume).
void BM_Epsilon_Qhull(benchmark::State& state, const Matrix6X& w) {
  for (auto _ : state) benchmark::DoNotOptimize(computeWrenchHull(w).epsilon());
  state.counters["epsilon"] = computeWrenchHull(w).epsilon();
}

void BM_QDistanceMinus(benchmark::State& state, const Matrix6X& w, bool gradient) {
  QDistanceSolver solver;
  for (auto _ : state) benchmark::DoNotOptimize(solver.minus(w, Vector6::Zero(), gradient).value);
  const QDistanceResult r = solver.minus(w, Vector6::Zero(), gradient);
  state.counters["d_Q"] = r.value;
  state.counters["lp_pivots"] = r.lp_iterations;
  state.counters["differentiable"] = r.differentiability == Differentiability::Differentiable;
}

void BM_QDistanceMinus_Glpk(benchmark::State& state, const Matrix6X& w) {
  const Matrix6X q = QSet::regularSimplex().vertices();
  for (auto _ : state) benchmark::DoNotOptimize(referenceQDistanceMinus(w, q, Vector6::Zero()));
  state.counters["d_Q"] = referenceQDistanceMinus(w, q, Vector6::Zero());
}

void BM_QDistanceGradientWrtPositions(benchmark::State& state) {
  const auto contacts = differentiableFiveContactGrasp();
  QDistanceSolver solver;
  for (auto _ : state) {
    const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, seedOptions());
    const QDistanceResult r = solver.distance(w.wrenches, Vector6::Zero(), true);
    benchmark::DoNotOptimize(positionGradient(w, r.wrench_gradient));
  }
}

void BM_ForceClosure_QDistance(benchmark::State& state) {
  QDistanceSolver solver;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        forceClosureByQDistance(solver.distance(seedWrenches(), Vector6::Zero())));
}

void BM_ForceClosure_Hull(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(forceClosureByHull(computeWrenchHull(seedWrenches())));
}

void BM_ForceClosure_RankLp(benchmark::State& state) {
  const auto contacts = seedCylinderContacts();
  for (auto _ : state)
    benchmark::DoNotOptimize(forceClosureByRankAndLp(contacts, seedOptions()).forceClosed());
}

void BM_FullAnalysis(benchmark::State& state) {
  GraspAnalysisRequest request;
  request.contacts = seedCylinderContacts();
  request.wrench_space = seedOptions();
  for (auto _ : state) benchmark::DoNotOptimize(analyzeGrasp(request).epsilon);
}

// D′ of seed §5.3 for the seed cylinder grasp, 5 contacts × 4 deviated points at 4 mm: the
// nominal hull (SimplicialHull), its facet planes, and the dot-product loops.
void BM_DeviatedQuality(benchmark::State& state) {
  const auto cylinder = makeCylinder(0.0225, 0.13);
  const auto contacts = seedCylinderContacts();
  std::vector<std::vector<Contact>> deviated;
  for (const Contact& c : contacts)
    deviated.push_back(deviatedContacts(*cylinder, c.position, 0.004, 4));
  const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, seedOptions());
  SimplicialHull hull;
  double d = 0.0;
  for (auto _ : state) {
    hull.compute(w.wrenches);
    d = deviatedQuality(w, facetPlanes(hull), deviated, seedOptions());
    benchmark::DoNotOptimize(d);
  }
  state.counters["d_prime"] = d;
}

// ICRs of all five fingers of the seed cylinder grasp on a 10 000-node cylinder (125 × 80),
// Q_r = 0.5 Q_s: the starting hull (qhull, for its exact facets) and the region growing.
void BM_IndependentContactRegions(benchmark::State& state) {
  const auto cylinder = makeCylinder(0.0225, 0.13);
  const SurfaceGraph graph = discretizeSurface(*cylinder, 125, 80);
  std::vector<int> nodes;
  for (const Contact& c : seedCylinderContacts()) {
    Eigen::Index best;
    (graph.points.colwise() - c.position).colwise().squaredNorm().minCoeff(&best);
    nodes.push_back(static_cast<int>(best));
  }
  IcrResult r;
  for (auto _ : state) {
    r = independentContactRegions(graph, nodes, seedOptions(), 0.5);
    benchmark::DoNotOptimize(r.regions.data());
  }
  std::size_t total = 0;
  for (const auto& region : r.regions) total += region.size();
  state.counters["region_nodes"] = static_cast<double>(total);
  state.counters["surface_nodes"] = static_cast<double>(graph.points.cols());
}

}  // namespace

BENCHMARK(BM_IndependentContactRegions)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DeviatedQuality)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Epsilon, seed_cylinder, seedWrenches())->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Epsilon, generic, genericWrenches())->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Epsilon_Qhull, seed_cylinder, seedWrenches())->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Epsilon_Qhull, generic, genericWrenches())->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QDistanceMinus, seed_cylinder_value, seedWrenches(), false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QDistanceMinus, generic_value, genericWrenches(), false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QDistanceMinus, generic_with_gradient, genericWrenches(), true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QDistanceMinus_Glpk, seed_cylinder_value, seedWrenches())
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QDistanceMinus_Glpk, generic_value, genericWrenches())
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_QDistanceGradientWrtPositions)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForceClosure_QDistance)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForceClosure_Hull)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForceClosure_RankLp)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullAnalysis)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
