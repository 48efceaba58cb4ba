// Each finger's pre-shape for a clean closing; see closing_preshape.hpp.
#include "sequencer/closing_preshape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>

#include "planner/fingertip_contact.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/finger_kinematics.hpp"

namespace graspd::sequencer {

namespace {

// One finger, its chain and the geometry it closes onto. What closes is the fingertip's
// contact sphere (radius r around `centre_local`, planner/fingertip_contact.hpp), for r = 0 the
// tip point: "the tip" below is the sphere's centre, which touches at sd = r.
struct FingerScene {
  online::FingerKinematics chain;
  const Eigen::VectorXd& lower;
  const Eigen::VectorXd& upper;
  const planner::ObjectShape& shape;
  Eigen::Isometry3d hand_in_object;
  Eigen::Vector3d contact;       // the planned contact, {H}
  Eigen::Vector3d centre_local;  // the sphere's centre in the distal frame (the tip for r = 0)
  double radius = 0.0;           // r, m

  int distal() const { return static_cast<int>(chain.model().rows.size()) - 1; }
  Eigen::Vector3d tip(const Eigen::VectorXd& q) {
    (void)chain.update(std::span<const double>(q.data(), static_cast<std::size_t>(q.size())));
    return chain.point(distal(), centre_local);
  }
  double gap(const Eigen::VectorXd& q) { return shape.signedDistance(hand_in_object * tip(q)) - radius; }
  // Where the sphere centred at `centre` ({H}) meets the surface: c − r·∇sd(c), as the planner has it.
  Eigen::Vector3d touch(const Eigen::Vector3d& centre) const {
    return centre - radius * (hand_in_object.linear().transpose() * planner::signedDistanceGradient(shape, hand_in_object * centre));
  }
  void tipJacobian(Eigen::Matrix3Xd& out) const { chain.pointJacobian(distal(), chain.point(distal(), centre_local), out); }
};

// The closing line from `start` through `planned` and past it; a candidate is clean when it
// starts off the surface and first touches within the tolerance of the planned contact.
bool cleanClosing(FingerScene& scene, const Eigen::VectorXd& start, const Eigen::VectorXd& planned,
                  const PreshapeSettings& s, FingerPreshape& out) {
  out.gap = scene.gap(start);
  const Eigen::VectorXd travel = planned - start;
  const double farthest = travel.cwiseAbs().maxCoeff();
  if (!(out.gap > 0.0) || farthest <= 0.0) return false;
  const double end = 1.0 + s.overshoot / farthest;
  const int samples = static_cast<int>(std::ceil(end * farthest / s.path_step));
  Eigen::Vector3d previous = scene.tip(start);
  for (int i = 1; i <= samples; ++i) {
    const Eigen::VectorXd q = start + travel * (end * i / samples);
    const Eigen::Vector3d tip = scene.tip(q);
    const Eigen::Vector3d tip_o = scene.hand_in_object * tip;
    if (scene.shape.signedDistance(tip_o) <= scene.radius) {
      out.first_touch_offset = (scene.touch(tip) - scene.contact).norm();
      // Head-on: the tip moves into the surface, not along it (a grazing tip slides and pushes).
      const Eigen::Vector3d motion = scene.hand_in_object.linear() * (tip - previous);
      out.approach_angle = std::acos(std::clamp(-motion.normalized().dot(scene.shape.outwardNormal(tip_o)), -1.0, 1.0));
      return out.first_touch_offset <= s.touch_tolerance && out.approach_angle <= s.max_approach_angle;
    }
    previous = tip;
  }
  return false;  // the line never meets the surface
}

// Damped least squares of the finger's joints q toward the tip position `target`; returns the
// distance left.
double solveTip(FingerScene& scene, Eigen::VectorXd& q, const Eigen::Vector3d& target, const PreshapeSettings& s) {
  Eigen::Matrix3Xd jacobian(3, q.size());
  for (int it = 0; it < s.ik_iterations; ++it) {
    const Eigen::Vector3d e = target - scene.tip(q);
    if (e.norm() < 1e-5) break;
    scene.tipJacobian(jacobian);
    const Eigen::Matrix3d jjt = jacobian * jacobian.transpose() + s.ik_damping * s.ik_damping * Eigen::Matrix3d::Identity();
    q = (q + jacobian.transpose() * jjt.ldlt().solve(e)).cwiseMax(scene.lower).cwiseMin(scene.upper);
  }
  return (target - scene.tip(q)).norm();
}

// The tip backed off along the normal, in ten steps so the solver stays on the plan's branch;
// the posture of the last step it reached within a millimetre, and how far that was.
std::pair<Eigen::VectorXd, double> standoffPosture(FingerScene& scene, const Eigen::VectorXd& planned,
                                                   const PreshapeSettings& s) {
  const Eigen::Vector3d normal =
      scene.hand_in_object.linear().transpose() * scene.shape.outwardNormal(scene.hand_in_object * scene.contact);
  const Eigen::Vector3d start = scene.contact + scene.radius * normal;  // the sphere's centre at the plan
  Eigen::VectorXd q = planned, kept = planned;
  double reached = 0.0;
  constexpr int kSteps = 10;
  for (int k = 1; k <= kSteps; ++k) {
    const double d = s.standoff * k / kSteps;
    if (solveTip(scene, q, start + d * normal, s) > 1e-3) break;
    kept = q;
    reached = d;
  }
  return {kept, reached};
}

// A pre-shape to try, with its gap (one forward-kinematics call, where checking its closing
// line takes hundreds).
struct Candidate {
  Eigen::VectorXd q;
  std::string kind;
  double gap;
};

// The clean candidate with the largest gap, the earliest of equal ones (null if none is clean),
// its closing described in `best`. The closing lines are walked in order of decreasing gap and
// the walk stops at the first clean one: the same winner as walking every line, at a fraction
// of the cost (the search took 10 ms of the supervisor's step at each plan's arrival).
const Candidate* cleanestCandidate(FingerScene& scene, const std::vector<Candidate>& candidates,
                                   const Eigen::VectorXd& planned, const PreshapeSettings& s,
                                   FingerPreshape& best) {
  std::vector<std::size_t> order(candidates.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return candidates[a].gap > candidates[b].gap; });
  for (const std::size_t i : order) {
    if (!(candidates[i].gap > 0.0)) break;  // the rest start on or inside the surface
    FingerPreshape candidate{0.0, 0.0, 0.0, candidates[i].kind};
    if (cleanClosing(scene, candidates[i].q, planned, s, candidate)) {
      best = candidate;
      return &candidates[i];
    }
  }
  return nullptr;
}

}  // namespace

ClosingPreshape closingPreshape(const online::HandModel& hand, const planner::ObjectShape& shape,
                                const Eigen::Isometry3d& object_in_hand, const Eigen::VectorXd& planned,
                                const Eigen::VectorXd& open, const PreshapeSettings& s) {
  ClosingPreshape out{planned, {}};
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const auto fi = static_cast<std::size_t>(f);
    const int n = hand.fingers[fi].actuated_count;
    const int offset = hand.jointOffset(f);
    const online::FingerModel& model = hand.fingers[fi];
    const double radius = planner::fingertipRadius(model, s.contact_radius);
    FingerScene scene{online::FingerKinematics(model), hand.lower[fi], hand.upper[fi], shape,
                      object_in_hand.inverse(), Eigen::Vector3d::Zero(), planner::sphereCentreInDistal(model, radius), radius};
    const Eigen::VectorXd q_plan = planned.segment(offset, n);
    scene.contact = scene.touch(scene.tip(q_plan));
    std::vector<Candidate> candidates;
    char kind[48];
    for (int k = s.opening_steps; k >= 1; --k) {
      const double opening = s.opening * k / s.opening_steps;
      Eigen::VectorXd q = q_plan;
      for (int j = 1; j < n; ++j) {  // the flexions: every actuated joint but the abduction
        const double o = open[offset + j];
        q[j] = o < q_plan[j] ? std::max(q_plan[j] - opening, o) : std::min(q_plan[j] + opening, o);
      }
      std::snprintf(kind, sizeof kind, "opened %.1f°", opening / online::kRadiansPerDegree);
      candidates.push_back({q, kind, scene.gap(q)});
      // One joint turned alone, either way, within its limits.
      for (int j = 0; j < n; ++j)
        for (const double sign : {-1.0, 1.0}) {
          q = q_plan;
          q[j] = std::clamp(q_plan[j] + sign * opening, scene.lower[j], scene.upper[j]);
          std::snprintf(kind, sizeof kind, "joint %d turned %+.1f°", j + 1, (q[j] - q_plan[j]) / online::kRadiansPerDegree);
          candidates.push_back({q, kind, scene.gap(q)});
        }
    }
    const auto [q_standoff, reached] = standoffPosture(scene, q_plan, s);
    std::snprintf(kind, sizeof kind, "standoff %.1f mm", reached * 1e3);
    if (reached > 0.0) candidates.push_back({q_standoff, kind, scene.gap(q_standoff)});
    FingerPreshape best{0.0, 0.0, 0.0, "planned"};
    Eigen::VectorXd best_q = q_plan;
    if (const Candidate* c = cleanestCandidate(scene, candidates, q_plan, s, best)) best_q = c->q;
    out.posture.segment(offset, n) = best_q;
    out.fingers.push_back(best);
  }
  return out;
}

}  // namespace graspd::sequencer
