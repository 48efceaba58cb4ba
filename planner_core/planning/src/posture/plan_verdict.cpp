// Ranking and describing stage results; see plan_verdict.hpp.
#include "plan_verdict.hpp"

#include <algorithm>
#include <sstream>

namespace graspd::planner {

namespace {

std::pair<ConstraintFamily, std::string> worstRhc(const StageResult& s, double tol,
                                                  double joint_limit_tolerance) {
  const ConstraintReport& c = s.constraints;
  std::ostringstream text;
  if (c.joint_limits > joint_limit_tolerance) {
    text << "a joint is " << c.joint_limits << " rad beyond its limit";
    return {ConstraintFamily::JointLimits, text.str()};
  }
  if (c.surface / tol >= std::max(c.penetration, c.abduction) / tol) {
    text << "a fingertip stays " << c.surface << " m off the surface";
    return {ConstraintFamily::FingertipOnSurface, text.str()};
  }
  if (c.penetration >= c.abduction) {
    // A pad-tilt row (posture_problem.hpp, PadTilt) is a no-penetration row of a probe point.
    if (c.deepest_solid.find("pad's probe") != std::string::npos)
      text << "the " << c.deepest_solid << " misses its clearance by " << c.penetration << " m";
    else
      text << "the " << c.deepest_solid << " reaches " << c.penetration << " m into the object";
    return {ConstraintFamily::NoPenetration, text.str()};
  }
  text << "the abduction ordering is violated by " << c.abduction << " rad";
  return {ConstraintFamily::AbductionOrder, text.str()};
}

}  // namespace

bool better(const StageResult& a, const StageResult& b) {
  if (a.meets_hand_constraints != b.meets_hand_constraints) return a.meets_hand_constraints;
  if (a.force_closed != b.force_closed) return a.force_closed;
  return a.q_distance < b.q_distance;
}

bool closerToFeasible(const StageResult& a, const StageResult& b) {
  if (a.meets_hand_constraints != b.meets_hand_constraints) return a.meets_hand_constraints;
  if (a.force_closed != b.force_closed) return a.force_closed;
  return a.d_prime > b.d_prime;
}

bool meetsEverything(const StageResult& s) {
  return s.meets_hand_constraints && s.force_closed && s.d_prime > 0.0;
}

std::pair<ConstraintFamily, std::string> failureAt(const StageResult& s, double tol,
                                                   double joint_limit_tolerance, bool task) {
  if (!s.meets_hand_constraints) return worstRhc(s, tol, joint_limit_tolerance);
  if (!s.force_closed)
    return {ConstraintFamily::ForceClosure,
            "the posture is not force closed (d_Q = " + std::to_string(s.q_distance) + ")"};
  if (s.d_prime > 0.0 && s.held && !s.held->held) {
    const int k = s.held->failed_state;
    return {ConstraintFamily::JointTorques,
            "the planned contacts cannot hold the task within the joint torque limits " +
                (k == 0 ? std::string("in the hold") : "on the turn to task state " + std::to_string(k)) + " (" +
                s.held->reason + ")"};
  }
  return {ConstraintFamily::DeviatedContacts,
          std::string(task ? "a deviated contact loses the task (task margin "
                           : "a deviated contact loses force closure (D' ") +
              std::to_string(s.d_prime) + " ≤ 0)"};
}

}  // namespace graspd::planner
