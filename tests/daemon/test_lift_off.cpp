// The fingers lifted off a set-down object (sequencer/lift_off.hpp), on the seed's planned grasp
// of its cylinder: each contact point, by the finger's forward kinematics at the posture
// returned, rises the lift-off distance along the cylinder's outward normal there (the radial
// direction from its axis, worked out here from the plan's geometry, not from the shape code)
// with no sideways slide, or, for the one finger of this plan its joint limits keep from going
// straight out, rises less; a finger without contact keeps its joints; a finger its joint
// limits stop altogether stays within them and says how little it rose.
#include <catch2/catch.hpp>

#include "config/hand_config.hpp"
#include "config/plan_request.hpp"
#include "planner_online/finger_kinematics.hpp"
#include "sequencer/lift_off.hpp"
#include "support/config_paths.hpp"
#include "support/reference_plan.hpp"

using graspd::sequencer::FingerContact;
using graspd::testing::configPath;

namespace {

struct SeedGrasp {
  graspd::config::PlanRequest request = graspd::config::readPlanRequest(configPath("scenarios/seed_cylinder_task.yaml"));
  std::shared_ptr<const graspd::config::PlannedGrasp> plan = graspd::testing::readReferencePlan("seed_cylinder_task", request);
  const graspd::online::HandModel& hand = request.hand.model;
  Eigen::VectorXd joints = plan->result.final().posture.head(hand.jointCount());

  graspd::online::FingerKinematics chain(int f, const Eigen::VectorXd& q) const {
    graspd::online::FingerKinematics c(hand.fingers[static_cast<std::size_t>(f)]);
    graspd::online::updateChecked(c, q.segment(hand.jointOffset(f), hand.fingers[static_cast<std::size_t>(f)].actuated_count));
    return c;
  }
  static int lastRow(const graspd::online::FingerKinematics& c) { return static_cast<int>(c.model().rows.size()) - 1; }

  // Finger f's planned contact: its point in the fingertip frame and the cylinder's outward
  // normal there in {H} — the component of (contact − axis point) across the axis.
  FingerContact contact(int f) const {
    const Eigen::Isometry3d to_hand = plan->wrist_in_world.inverse();
    const Eigen::Vector3d p = to_hand * Eigen::Vector3d(plan->contacts.col(f));
    const Eigen::Vector3d centre = to_hand * request.object.pose.translation();
    const Eigen::Vector3d axis = to_hand.linear() * request.object.pose.linear().col(2);
    Eigen::Vector3d radial = (p - centre) - (p - centre).dot(axis) * axis;
    const auto c = chain(f, joints);
    return FingerContact{c.frame(lastRow(c)).inverse() * p, radial.normalized()};
  }
  Eigen::Vector3d contactPoint(int f, const Eigen::VectorXd& q, const FingerContact& c) const {
    const auto k = chain(f, q);
    return k.point(lastRow(k), c.point_in_tip);
  }
};

}  // namespace

TEST_CASE("Lift-off raises every contact along the object's normal by its distance, with no slide along the surface", "[sequencer]") {
  SeedGrasp g;
  std::vector<std::optional<FingerContact>> contacts;
  for (int f = 0; f < g.hand.fingerCount(); ++f) contacts.push_back(g.contact(f));
  contacts[2].reset();  // the middle finger has no contact: it keeps its joints
  const graspd::sequencer::LiftOffSettings settings;
  const auto lift = graspd::sequencer::liftOffPosture(g.hand, g.joints, contacts, settings);
  REQUIRE(lift.posture.size() == g.joints.size());
  for (int f = 0; f < g.hand.fingerCount(); ++f) {
    CAPTURE(f);
    const int offset = g.hand.jointOffset(f), n = g.hand.fingers[static_cast<std::size_t>(f)].actuated_count;
    for (int k = 0; k < n; ++k) {
      CHECK(lift.posture[offset + k] >= g.hand.lower[static_cast<std::size_t>(f)][k] - 1e-12);
      CHECK(lift.posture[offset + k] <= g.hand.upper[static_cast<std::size_t>(f)][k] + 1e-12);
    }
    if (!contacts[static_cast<std::size_t>(f)]) {
      CHECK(lift.posture.segment(offset, n) == g.joints.segment(offset, n));
      CHECK(lift.lifted[static_cast<std::size_t>(f)] == 0.0);
      continue;
    }
    const FingerContact& c = *contacts[static_cast<std::size_t>(f)];
    const Eigen::Vector3d moved = g.contactPoint(f, lift.posture, c) - g.contactPoint(f, g.joints, c);
    const double along = moved.dot(c.outward_normal);
    CHECK(lift.lifted[static_cast<std::size_t>(f)] == Approx(along).margin(1e-9));
    if (f == 1) {
      // The index's first flexion is 1.2° above its 5° limit in this plan: straight out needs it
      // lower. It rises less, along a path that still leaves the surface at once.
      CHECK(along > 0.5 * settings.distance);
      CHECK(along < settings.distance);
      continue;
    }
    // Gauss–Newton on a 3-joint finger reaches the point to well under a micrometre.
    CHECK(along == Approx(settings.distance).margin(1e-6));
    CHECK((moved - along * c.outward_normal).norm() < 1e-6);
  }
}

TEST_CASE("A finger its joint limits stop lifts less, stays within them and says how far it rose", "[sequencer]") {
  SeedGrasp g;
  // The index finger's joints at their lower limits, asked to move its contact the way that
  // needs them lower still: opposite to the direction its lowered joints would move it.
  const int f = 1, offset = g.hand.jointOffset(f), n = g.hand.fingers[1].actuated_count;
  g.joints.segment(offset, n) = g.hand.lower[1];
  FingerContact c = g.contact(f);
  Eigen::VectorXd lower = g.joints;
  lower.segment(offset, n) = g.hand.lower[1].array() - 0.05;
  const Eigen::Vector3d towards_lower = g.contactPoint(f, lower, c) - g.contactPoint(f, g.joints, c);
  c.outward_normal = towards_lower.normalized();
  std::vector<std::optional<FingerContact>> contacts(static_cast<std::size_t>(g.hand.fingerCount()));
  contacts[1] = c;
  const auto lift = graspd::sequencer::liftOffPosture(g.hand, g.joints, contacts);
  for (int k = 0; k < n; ++k) CHECK(lift.posture[offset + k] >= g.hand.lower[1][k] - 1e-12);
  const double along = (g.contactPoint(f, lift.posture, c) - g.contactPoint(f, g.joints, c)).dot(c.outward_normal);
  CHECK(lift.lifted[1] == Approx(along).margin(1e-9));
  CHECK(lift.lifted[1] < 0.5 * graspd::sequencer::LiftOffSettings{}.distance);
}
