// The two-stage posture optimisation: every plan meets the RHC to 1e-6 m, is force closed by an
// independent test and keeps D′ > 0 (or the task) on an independent hull; plans are
// deterministic; a hand with three fingers plans too; infeasible problems name the constraint
// family that failed. And the Monte Carlo robustness study on those plans.
#include <catch2/catch.hpp>

#include <numbers>
#include <random>

#include "config/hand_config.hpp"
#include "config/plan_request.hpp"
#include "planner/deviated_quality.hpp"
#include "planner/force_closure.hpp"
#include "planner/grasp_robustness.hpp"
#include "planner/posture_optimizer.hpp"
#include "planner/quality_measures.hpp"
#include "planner/task_wrench_set.hpp"
#include "planner/wrench_hull.hpp"
#include "planner_online/external_wrench_set.hpp"
#include "planner_online/invalid_input.hpp"
#include "support/config_paths.hpp"
#include "support/random_plan_requests.hpp"

using namespace graspd::planner;
using graspd::testing::configPath;

namespace {

HandModel hand(const char* file) {
  return graspd::config::loadHandConfig(configPath(std::string("hands/") + file)).model;
}

PlannerSettings seedSettings(const ObjectShape& shape) {
  PlannerSettings s;
  s.problem.wrench.friction = 0.3;
  s.problem.wrench.cone_edges = 8;
  s.problem.wrench.torque_scale = shape.boundingRadius();
  s.problem.deviation_radius = 0.004;
  s.rng_seed = 1;  // as config/scenarios/seed_cylinder.yaml
  return s;
}

std::vector<Contact> contactsAt(const HandModel& h, const ObjectShape& shape,
                                const Eigen::VectorXd& v) {
  HandPosture p(h);
  p.update(v);
  std::vector<Contact> out;
  for (int f = 0; f < h.fingerCount(); ++f)
    out.push_back({p.tip(f), -shape.outwardNormal(p.tip(f))});
  return out;
}

// The deviated contacts of §5.3 around each contact, and the facets of qhull's hull of the
// nominal wrenches: an independent check of what the planner computes on its own hull.
struct IndependentCheck {
  PrimitiveWrenches wrenches;
  std::vector<FacetPlane> facets;
  std::vector<std::vector<Contact>> deviated;
};

IndependentCheck independentCheck(const std::vector<Contact>& contacts, const ObjectShape& shape,
                                  const WrenchSpaceOptions& options) {
  IndependentCheck c;
  c.wrenches = buildPrimitiveWrenches(contacts, options);
  c.facets = facetPlanes(computeWrenchHull(c.wrenches.wrenches));
  for (const Contact& k : contacts)
    c.deviated.push_back(deviatedContacts(shape, k.position, 0.004, 4));
  return c;
}

// The smallest signed distance over a fine sampling of a segment (400 points), and of a
// convex polygon (a fan of triangles, 40 × 40 barycentric samples each): an independent check
// of solid_clearance.hpp's minimisers.
double sampledDepth(const ObjectShape& shape, const Vector3& a, const Vector3& b) {
  double least = HUGE_VAL;
  for (int k = 0; k <= 400; ++k)
    least = std::min(least, shape.signedDistance(a + k / 400.0 * (b - a)));
  return least;
}

double sampledDepth(const ObjectShape& shape, const std::vector<Vector3>& corners) {
  double least = HUGE_VAL;
  for (std::size_t t = 1; t + 1 < corners.size(); ++t) {
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; i + j <= 40; ++j) {
        const Vector3 x = corners[0] + i / 40.0 * (corners[t] - corners[0]) +
                          j / 40.0 * (corners[t + 1] - corners[0]);
        least = std::min(least, shape.signedDistance(x));
      }
    }
  }
  return least;
}

// The RHC recomputed from the kinematics, independently of PostureProblem: fingertips on the
// surface, joint limits, the abduction order, and no part of any link capsule or palm plate
// inside the object (fine sampling, not the planner's minimisers).
void requireHandConstraints(const HandModel& h, const ObjectShape& shape,
                            const Eigen::VectorXd& v) {
  HandPosture p(h);
  p.update(v);
  for (int f = 0; f < h.fingerCount(); ++f) {
    INFO("finger " << h.finger_names[f]);
    CHECK(std::abs(shape.signedDistance(p.tip(f))) <= 1e-6);
    for (const LinkCapsule& c : h.link_capsules[f]) {
      INFO("capsule on DH row " << c.row);
      CHECK(sampledDepth(shape, p.linkPoint(f, c.row, c.from), p.linkPoint(f, c.row, c.to)) >=
            c.radius - 1e-6);
    }
    for (int k = 0; k < h.fingers[f].actuated_count; ++k) {
      CHECK(v[h.jointOffset(f) + k] >= h.lower[f][k]);
      CHECK(v[h.jointOffset(f) + k] <= h.upper[f][k]);
    }
  }
  for (const PalmPlate& plate : h.palm_plates) {
    std::vector<Vector3> corners;
    for (const Vector3& c : plate.corners) corners.push_back(p.handPoint(c));
    CHECK(sampledDepth(shape, corners) >= plate.half_thickness - 1e-6);
  }
  for (std::size_t j = 0; j + 1 < h.abduction_order.size(); ++j) {
    CHECK(v[h.jointOffset(h.abduction_order[j]) + h.abduction_joint] <=
          v[h.jointOffset(h.abduction_order[j + 1]) + h.abduction_joint] + 1e-6);
  }
}

// The plan of config/scenarios/seed_cylinder.yaml, made once for the tests that read it.
struct SeedCylinderPlan {
  std::shared_ptr<ObjectShape> cylinder = makeCylinder(0.0225, 0.13);
  HandModel dlr = hand("dlr_hit2.yaml");
  PlannerSettings settings = seedSettings(*cylinder);
  PlanResult plan = planGrasp(dlr, *cylinder, settings);
};

const SeedCylinderPlan& seedCylinderPlan() {
  static const SeedCylinderPlan p;
  return p;
}

}  // namespace

TEST_CASE("the seed cylinder plan: RHC, force closure and D' > 0, checked independently") {
  const auto& [cylinder, dlr, settings, plan] = seedCylinderPlan();
  REQUIRE(plan.feasible);
  REQUIRE(plan.stage2);
  CHECK_FALSE(plan.failed);
  const Eigen::VectorXd& v = plan.final().posture;
  requireHandConstraints(dlr, *cylinder, v);

  // Force closure by rank + LP, and D′ on qhull's facets (the planner uses its own hull).
  const auto contacts = contactsAt(dlr, *cylinder, v);
  CHECK(forceClosureByRankAndLp(contacts, settings.problem.wrench).forceClosed());
  const IndependentCheck check = independentCheck(contacts, *cylinder, settings.problem.wrench);
  const double d_prime =
      deviatedQuality(check.wrenches, check.facets, check.deviated, settings.problem.wrench);
  CHECK(d_prime > 0.0);
  CHECK(d_prime == Approx(plan.final().d_prime).margin(1e-7));
  CHECK(plan.final().q_distance < -settings.problem.force_closure_margin * 0.999);
  CHECK(plan.stage1_best.force_closed);
  CHECK(plan.stage1_best.q_distance <= plan.stage1.q_distance);  // the best d_Q of all starts

  // The compatibility index without damping is the seed's formula (quality_measures.hpp).
  PostureProblemSettings undamped = settings.problem;
  undamped.compatibility_damping = 0.0;
  PostureProblem problem(HandPosture(dlr), *cylinder, undamped);
  HandPosture p(dlr);
  p.update(v);
  std::vector<Eigen::MatrixXd> jacobians;
  std::vector<Matrix3X> edges;
  for (int f = 0; f < 5; ++f) {
    jacobians.push_back(p.fingerJacobianInObject(f));
    const FrictionCone cone(ContactFrame::fromNormal(contacts[f].normal), 0.3, 8,
                            EdgeNormalization::UnitLength);
    edges.push_back(cone.edges());
  }
  CHECK(problem.compatibility(v, nullptr) ==
        Approx(compatibilityIndex(jacobians, edges).total).epsilon(1e-12));
}

TEST_CASE("plans are deterministic given the seed, and the seed matters") {
  const auto sphere = makeSphere(0.035);
  const HandModel three = hand("generic_three_finger.yaml");
  PlannerSettings s = seedSettings(*sphere);
  s.problem.wrench.friction = 0.5;
  s.starts = 6;
  s.run_stage2 = false;
  const PlanResult a = planGrasp(three, *sphere, s), b = planGrasp(three, *sphere, s);
  CHECK(a.final().posture == b.final().posture);
  s.rng_seed = 3;
  const PlanResult c = planGrasp(three, *sphere, s);
  CHECK(c.final().posture != a.final().posture);
}

TEST_CASE("the plan is bit for bit the same whatever the thread count") {
  // Seed 2 on the seed cylinder needs more than one stage-2 attempt, so the batches of
  // attempts (one per worker) are exercised, not only the parallel starts.
  const auto cylinder = makeCylinder(0.0225, 0.13);
  const HandModel dlr = hand("dlr_hit2.yaml");
  PlannerSettings s = seedSettings(*cylinder);
  s.rng_seed = 2;
  s.threads = 1;
  const PlanResult one = planGrasp(dlr, *cylinder, s);
  CHECK(one.stage2_attempts > 1);
  for (const int threads : {2, 3}) {
    s.threads = threads;
    const PlanResult many = planGrasp(dlr, *cylinder, s);
    INFO(threads << " threads");
    CHECK(many.feasible == one.feasible);
    CHECK(many.start == one.start);
    CHECK(many.rounds == one.rounds);
    CHECK(many.final().posture == one.final().posture);  // bitwise
    CHECK(many.final().d_prime == one.final().d_prime);
    CHECK(many.stage1_best.posture == one.stage1_best.posture);
  }
}

TEST_CASE("a three-finger hand plans a robust grasp of a sphere") {
  const auto sphere = makeSphere(0.035);
  const HandModel three = hand("generic_three_finger.yaml");
  PlannerSettings s = seedSettings(*sphere);
  s.problem.wrench.friction = 0.5;
  s.starts = 16;
  const PlanResult plan = planGrasp(three, *sphere, s);
  REQUIRE(plan.feasible);
  requireHandConstraints(three, *sphere, plan.final().posture);
  const auto contacts = contactsAt(three, *sphere, plan.final().posture);
  CHECK(contacts.size() == 3);
  CHECK(forceClosureByRankAndLp(contacts, s.problem.wrench).forceClosed());
  CHECK(plan.final().d_prime > 0.0);
}

TEST_CASE("the seed's task: the plan keeps the task wrench set for every deviated contact") {
  const auto cylinder = makeCylinder(0.0225, 0.13);
  const HandModel dlr = hand("dlr_hit2.yaml");
  PlannerSettings s = seedSettings(*cylinder);
  std::vector<Vector3> gravity;
  for (const double deg : {0.0, 30.0, 60.0, 90.0})
    gravity.push_back(Eigen::AngleAxisd(-deg * std::numbers::pi / 180, Vector3::UnitZ()) *
                      Vector3(0, -9.81, 0));
  const Matrix6X external = weightWrenches(0.1, gravity, centerOfMassSamples(0.03, 2));
  const TaskWrenchSet task = taskWrenchSet(external, *s.problem.wrench.torque_scale, 20.0);
  CHECK(task.wrenches.cols() == 32);
  CHECK(task.q.size() == 39);
  s.problem.q = task.q;
  s.problem.task = task.wrenches;
  s.rng_seed = 1;  // as config/scenarios/seed_cylinder_task.yaml
  const PlanResult plan = planGrasp(dlr, *cylinder, s);
  REQUIRE(plan.feasible);
  requireHandConstraints(dlr, *cylinder, plan.final().posture);
  const auto contacts = contactsAt(dlr, *cylinder, plan.final().posture);
  const IndependentCheck c = independentCheck(contacts, *cylinder, s.problem.wrench);
  const TaskRobustness check =
      taskRobustness(c.wrenches, c.facets, c.deviated, s.problem.wrench, task.wrenches);
  CHECK(check.holds);
  // d_Q with the task as Q: ≤ −1 means Σ f_n = F_G = 20 N already holds every disturbance.
  CHECK(plan.final().q_distance < -1.0);
}

TEST_CASE("infeasible requests name the constraint family that failed") {
  const HandModel dlr = hand("dlr_hit2.yaml");
  SECTION("a sphere the hand cannot enclose") {
    const auto big = makeSphere(0.4);
    PlannerSettings s = seedSettings(*big);
    s.starts = 4;
    const PlanResult plan = planGrasp(dlr, *big, s);
    CHECK_FALSE(plan.feasible);
    REQUIRE(plan.failed);
    CHECK(*plan.failed != ConstraintFamily::DeviatedContacts);
    CHECK_FALSE(plan.failure.empty());
  }
  SECTION("deviated contacts nobody can keep: 2 cm deviation on the seed cylinder") {
    const auto cylinder = makeCylinder(0.0225, 0.13);
    PlannerSettings s = seedSettings(*cylinder);
    s.problem.deviation_radius = 0.02;
    s.starts = 8;
    s.margin_search_steps = 20;
    s.rounds = 2;
    const PlanResult plan = planGrasp(dlr, *cylinder, s);
    CHECK_FALSE(plan.feasible);
    CHECK_FALSE(plan.robust);
    REQUIRE(plan.failed);
    CHECK(*plan.failed == ConstraintFamily::DeviatedContacts);
    CHECK(plan.failure.find("D'") != std::string::npos);
    CHECK(plan.stage1.force_closed);  // stage 1 still found a force-closed posture
    CHECK(plan.rounds == 2);
    CHECK(plan.stage2_attempts >= 2);
    // The posture returned is stage 2's best attempt, and it really is what the verdict says:
    // within the RHC and force closed (checked independently), with D′ ≤ 0 on qhull's facets.
    REQUIRE(plan.stage2);
    CHECK(&plan.final() == &*plan.stage2);
    requireHandConstraints(dlr, *cylinder, plan.final().posture);
    const auto contacts = contactsAt(dlr, *cylinder, plan.final().posture);
    CHECK(forceClosureByRankAndLp(contacts, s.problem.wrench).forceClosed());
    const auto wrenches = buildPrimitiveWrenches(contacts, s.problem.wrench);
    std::vector<std::vector<Contact>> deviated;
    for (const Contact& k : contacts)
      deviated.push_back(deviatedContacts(*cylinder, k.position, 0.02, 4));
    const double d_prime = deviatedQuality(
        wrenches, facetPlanes(computeWrenchHull(wrenches.wrenches)), deviated, s.problem.wrench);
    CHECK(d_prime <= 0.0);
    CHECK(d_prime == Approx(plan.final().d_prime).margin(1e-7));
    CHECK(plan.failure.find(std::to_string(plan.final().d_prime)) != std::string::npos);

    // Stage 2 off: the force-closed stage-1 posture is returned, but not as a robust plan.
    s.run_stage2 = false;
    const PlanResult stage1_only = planGrasp(dlr, *cylinder, s);
    CHECK_FALSE(stage1_only.feasible);
    CHECK_FALSE(stage1_only.robust);
    CHECK(stage1_only.final().force_closed);
    REQUIRE(stage1_only.failed);
    CHECK(*stage1_only.failed == ConstraintFamily::DeviatedContacts);
    CHECK(stage1_only.failure.find("stage 2 is off") != std::string::npos);
  }
  SECTION("stage 2 off on a reachable deviation: robust only when D' > 0 really holds") {
    const auto sphere = makeSphere(0.035);
    const HandModel three = hand("generic_three_finger.yaml");
    PlannerSettings s = seedSettings(*sphere);
    s.problem.wrench.friction = 0.5;
    s.starts = 16;
    s.run_stage2 = false;
    const PlanResult plan = planGrasp(three, *sphere, s);
    CHECK(plan.feasible == plan.robust);
    // The verdict against D′ recomputed on qhull's facets, not the planner's own number.
    const auto contacts = contactsAt(three, *sphere, plan.final().posture);
    const IndependentCheck check = independentCheck(contacts, *sphere, s.problem.wrench);
    const double d_prime =
        deviatedQuality(check.wrenches, check.facets, check.deviated, s.problem.wrench);
    CHECK(plan.robust == (d_prime > 0.0));
    CHECK_FALSE(plan.stage2);
  }
  CHECK_THROWS_AS(planGrasp(dlr, *makeSphere(0.03),
                            [] {
                              PlannerSettings s;
                              s.starts = 0;
                              return s;
                            }()),
                  InvalidInput);
}

TEST_CASE("Monte Carlo robustness: exact joints reproduce the plan, errors cost quality") {
  const auto& [cylinder, dlr, s, plan] = seedCylinderPlan();
  REQUIRE(plan.feasible);
  HandPosture posture(dlr);
  RobustnessSettings r;
  r.samples = 200;
  r.joint_error = 0.0;
  const RobustnessResult exact =
      graspRobustness(posture, *cylinder, plan.final().posture, s.problem.wrench, s.problem.q, r);
  CHECK(exact.probability == 1.0);
  CHECK(exact.q_min == Approx(plan.final().q_distance).margin(1e-9));
  CHECK(exact.q_max == Approx(plan.final().q_distance).margin(1e-9));
  CHECK(exact.max_contact_shift < 1e-6);

  r.joint_error = 1.5 * std::numbers::pi / 180;
  r.samples = 2000;
  const RobustnessResult noisy =
      graspRobustness(posture, *cylinder, plan.final().posture, s.problem.wrench, s.problem.q, r);
  CHECK(noisy.probability > 0.99);
  CHECK(noisy.q_median > plan.final().q_distance);  // errors only lose quality, on the whole
  CHECK(noisy.max_contact_shift > 1e-3);
  CHECK(noisy.max_contact_shift < 0.006);  // 1.5° moves a fingertip a few mm (seed: 4 mm)
  const RobustnessResult again =
      graspRobustness(posture, *cylinder, plan.final().posture, s.problem.wrench, s.problem.q, r);
  CHECK(again.q_median == noisy.q_median);
  // On two and three workers: the same draws and the same sums, bit for bit.
  for (const int threads : {2, 3}) {
    RobustnessSettings parallel = r;
    parallel.threads = threads;
    const RobustnessResult p = graspRobustness(posture, *cylinder, plan.final().posture,
                                               s.problem.wrench, s.problem.q, parallel);
    INFO(threads << " threads");
    CHECK(p.force_closed == noisy.force_closed);
    CHECK(p.missed_contacts == noisy.missed_contacts);
    CHECK(p.q_min == noisy.q_min);
    CHECK(p.q_p05 == noisy.q_p05);
    CHECK(p.q_median == noisy.q_median);
    CHECK(p.q_p95 == noisy.q_p95);
    CHECK(p.q_max == noisy.q_max);
    CHECK(p.q_mean == noisy.q_mean);
    CHECK(p.mean_contact_shift == noisy.mean_contact_shift);
    CHECK(p.max_contact_shift == noisy.max_contact_shift);
  }
  CHECK(posture.variables() == plan.final().posture);  // left at the plan

  // The naive closing posture is no grasp at all.
  const RobustnessResult closing =
      graspRobustness(posture, *cylinder, plan.closing.posture, s.problem.wrench, s.problem.q, r);
  CHECK(closing.probability < noisy.probability);

  r.samples = 0;
  CHECK_THROWS_AS(
      graspRobustness(posture, *cylinder, plan.final().posture, s.problem.wrench, s.problem.q, r),
      InvalidInput);
  // Past the bound: refused naming the field before anything is drawn (10^9 draws would be 160 GB).
  r.samples = 1'000'000'000;
  CHECK_THROWS_WITH(
      graspRobustness(posture, *cylinder, plan.final().posture, s.problem.wrench, s.problem.q, r),
      Catch::StartsWith("samples: must be 1 … 1000000") && Catch::Contains("got 1000000000"));
  r.samples = 100;
  r.threads = 100000;
  CHECK_THROWS_WITH(
      graspRobustness(posture, *cylinder, plan.final().posture, s.problem.wrench, s.problem.q, r),
      Catch::StartsWith("threads: must be 0 (one per core) … 256"));
}

TEST_CASE("random objects plan with default settings, and every plan holds up independently") {
  // Each shape, sizes the hands span, random poses, μ in [0.3, 0.8], both hand models, every
  // optimiser setting at its default (support/random_plan_requests.hpp). The rate per shape
  // and per hand over a larger batch is in docs/robustness.md.
  constexpr int kPerShape = 5;
  int planned = 0, feasible = 0;
  for (const char* file : {"dlr_hit2.yaml", "generic_three_finger.yaml"}) {
    std::mt19937 rng(2026);
    const std::string hand_path = configPath(std::string("hands/") + file);
    for (const std::string& shape : graspd::testing::plannedShapes()) {
      for (int k = 0; k < kPerShape; ++k) {
        const auto doc = graspd::testing::randomPlanRequest(rng, hand_path, shape);
        const graspd::config::PlanRequest r = graspd::config::parsePlanRequest(doc, "/");
        const PlanResult plan = planGrasp(r.hand.model, *r.object.model, r.settings);
        ++planned;
        INFO(file << ": " << graspd::testing::describeRequest(doc) << ": " << plan.failure);
        if (!plan.feasible) {
          WARN("infeasible: " << file << ", " << graspd::testing::describeRequest(doc) << ": "
                              << plan.failure);
          REQUIRE(plan.failed);  // an honest verdict names its family
          continue;
        }
        ++feasible;
        const Eigen::VectorXd& v = plan.final().posture;
        requireHandConstraints(r.hand.model, *r.object.model, v);
        // Force closed on fine cones (64 edges, nearly the circular cone) by the rank + LP
        // test, and robust: D′ (or the task margin) > 0 recomputed on qhull's facets.
        const auto contacts = contactsAt(r.hand.model, *r.object.model, v);
        WrenchSpaceOptions fine = r.settings.problem.wrench;
        fine.cone_edges = 64;
        CHECK(forceClosureByRankAndLp(contacts, fine).forceClosed());
        const auto& ws = r.settings.problem.wrench;
        const auto wrenches = buildPrimitiveWrenches(contacts, ws);
        std::vector<std::vector<Contact>> deviated;
        for (const Contact& c : contacts)
          deviated.push_back(deviatedContacts(*r.object.model, c.position,
                                              r.settings.problem.deviation_radius,
                                              r.settings.problem.deviated_points));
        const double d_prime = deviatedQuality(
            wrenches, facetPlanes(computeWrenchHull(wrenches.wrenches)), deviated, ws);
        CHECK(d_prime > 0.0);
        CHECK(plan.robust);
      }
    }
  }
  INFO(feasible << " of " << planned << " feasible");
  CHECK(planned == 2 * 4 * kPerShape);
  CHECK(feasible >= 0.95 * planned);
}
