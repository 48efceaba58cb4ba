// The two-stage posture optimisation: every plan meets the RHC to 1e-6 m, is force closed by an
// independent test and keeps D′ > 0 (or the task) on an independent hull; plans are
// deterministic; a hand with three fingers plans too; infeasible problems name the constraint
// family that failed. And the Monte Carlo robustness study on those plans.
#include <catch2/catch.hpp>

#include <numbers>

#include "config/hand_config.hpp"
#include "planner_core/deviated_quality.hpp"
#include "planner_core/external_wrench_set.hpp"
#include "planner_core/force_closure.hpp"
#include "planner_core/grasp_robustness.hpp"
#include "planner_core/invalid_input.hpp"
#include "planner_core/posture_optimizer.hpp"
#include "planner_core/quality_measures.hpp"
#include "planner_core/task_wrench_set.hpp"
#include "planner_core/wrench_hull.hpp"
#include "support/config_paths.hpp"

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
  s.seed = 2;  // as config/scenarios/seed_cylinder.yaml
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

// The RHC recomputed from the kinematics, independently of PostureProblem.
void requireHandConstraints(const HandModel& h, const ObjectShape& shape,
                            const Eigen::VectorXd& v) {
  HandPosture p(h);
  p.update(v);
  for (int f = 0; f < h.fingerCount(); ++f) {
    INFO("finger " << h.finger_names[f]);
    CHECK(std::abs(shape.signedDistance(p.tip(f))) <= 1e-6);
    for (int k = 0; k < static_cast<int>(h.link_points[f].size()); ++k)
      CHECK(shape.signedDistance(p.linkPoint(f, k)) >= h.link_points[f][k].clearance - 1e-6);
    for (int k = 0; k < h.fingers[f].actuated; ++k) {
      CHECK(v[h.jointOffset(f) + k] >= h.lower[f][k]);
      CHECK(v[h.jointOffset(f) + k] <= h.upper[f][k]);
    }
  }
  for (int k = 0; k < static_cast<int>(h.palm_points.size()); ++k)
    CHECK(shape.signedDistance(p.palmPoint(k)) >= h.palm_points[k].clearance - 1e-6);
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
  const Eigen::VectorXd& v = plan.final().v;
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
  CHECK(a.final().v == b.final().v);
  s.seed = 3;
  const PlanResult c = planGrasp(three, *sphere, s);
  CHECK(c.final().v != a.final().v);
}

TEST_CASE("a three-finger hand plans a robust grasp of a sphere") {
  const auto sphere = makeSphere(0.035);
  const HandModel three = hand("generic_three_finger.yaml");
  PlannerSettings s = seedSettings(*sphere);
  s.problem.wrench.friction = 0.5;
  s.starts = 16;
  const PlanResult plan = planGrasp(three, *sphere, s);
  REQUIRE(plan.feasible);
  requireHandConstraints(three, *sphere, plan.final().v);
  const auto contacts = contactsAt(three, *sphere, plan.final().v);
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
  s.seed = 1;  // as config/scenarios/seed_cylinder_task.yaml
  s.starts = 24;
  const PlanResult plan = planGrasp(dlr, *cylinder, s);
  REQUIRE(plan.feasible);
  requireHandConstraints(dlr, *cylinder, plan.final().v);
  const auto contacts = contactsAt(dlr, *cylinder, plan.final().v);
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
    const PlanResult plan = planGrasp(dlr, *cylinder, s);
    CHECK_FALSE(plan.feasible);
    REQUIRE(plan.failed);
    CHECK(*plan.failed == ConstraintFamily::DeviatedContacts);
    CHECK(plan.failure.find("D'") != std::string::npos);
    CHECK(plan.stage1.force_closed);  // stage 1 still found a force-closed posture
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
      graspRobustness(posture, *cylinder, plan.final().v, s.problem.wrench, s.problem.q, r);
  CHECK(exact.probability == 1.0);
  CHECK(exact.q_min == Approx(plan.final().q_distance).margin(1e-9));
  CHECK(exact.q_max == Approx(plan.final().q_distance).margin(1e-9));
  CHECK(exact.max_contact_shift < 1e-6);

  r.joint_error = 1.5 * std::numbers::pi / 180;
  r.samples = 2000;
  const RobustnessResult noisy =
      graspRobustness(posture, *cylinder, plan.final().v, s.problem.wrench, s.problem.q, r);
  CHECK(noisy.probability > 0.99);
  CHECK(noisy.q_median > plan.final().q_distance);  // errors only lose quality, on the whole
  CHECK(noisy.max_contact_shift > 1e-3);
  CHECK(noisy.max_contact_shift < 0.006);  // 1.5° moves a fingertip a few mm (seed: 4 mm)
  const RobustnessResult again =
      graspRobustness(posture, *cylinder, plan.final().v, s.problem.wrench, s.problem.q, r);
  CHECK(again.q_median == noisy.q_median);

  // The naive closing posture is no grasp at all.
  const RobustnessResult closing =
      graspRobustness(posture, *cylinder, plan.closing.v, s.problem.wrench, s.problem.q, r);
  CHECK(closing.probability < noisy.probability);

  r.samples = 0;
  CHECK_THROWS_AS(
      graspRobustness(posture, *cylinder, plan.final().v, s.problem.wrench, s.problem.q, r),
      InvalidInput);
}
