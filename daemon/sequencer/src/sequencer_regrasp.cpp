// A closing that found the object off its planned pose, tried again: locate the object from the
// contacts the fingers have, re-plan the goal there, re-open and back out, reach again; see
// grasp_sequencer.hpp (regraspOrFail, onRegraspBackOut).
//
// Why from the contacts: a finger that misses or a contact outside its region means the object
// is not where the goal said (a put-down a few mm off, a nudge on the way in). The fingers that
// stopped on it touch its surface, so the position fit (object_position_fit.hpp) puts the object
// where those points lie on it; its height and orientation are kept (it rests on its support,
// and the fit keeps the orientation anyway). The new plan is checked like the first: planned
// anew by the worker (its ICRs and D′ hold, or PLANNING fails with the planner's reason), or a
// supplied plan moved rigidly with the object (config/object_relocation.hpp: the same grasp in
// {O}, refused when the move is not a slide on the table).
#include <cstdio>
#include <utility>

#include "config/json_fields.hpp"
#include "config/object_relocation.hpp"
#include "sequencer/grasp_motion.hpp"
#include "sequencer/grasp_sequencer.hpp"
#include "sequencer/object_position_fit.hpp"

namespace graspd::sequencer {

namespace {

// The object located from the fingers that touch it ({W}; its height kept: it rests on its
// support), or why it is not: `why` empty when located.
struct Located {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::size_t contacts = 0;
  double rms = 0.0;  // m, the contacts off its surface there
  std::string why;
};

Located locateFromTouchingFingers(const control::LoopSnapshot& s, int fingers, const planner::ObjectShape& shape,
                                  const Eigen::Isometry3d& given) {
  std::vector<Eigen::Vector3d> points;
  for (int f = 0; f < fingers; ++f) {
    const control::FingerState& finger = s.fingers[static_cast<std::size_t>(f)];
    // A finger stopped by its contact touches the object even when its load has since fallen
    // under the contact threshold (its spring goes slack once it stops); its point stays valid.
    if ((finger.stopped || finger.contact) && finger.point_valid) points.emplace_back(finger.point[0], finger.point[1], finger.point[2]);
  }
  Located l;
  l.contacts = points.size();
  if (points.empty()) {
    l.why = "no finger touches the object to locate it from";
    return l;
  }
  const Eigen::Isometry3d wrist = fromWristPose(s.arm.pose);
  const PositionFit fit = fitObjectPosition(shape, wrist.inverse() * given, points);
  if (!fit.converged) {
    const PositionFitSettings limits;
    const char* why = fit.shift > limits.max_shift ? "more than the fit believes"
                      : fit.fitted_rms > limits.max_rms ? "too far off its surface" : "the fit did not converge";
    char text[200];
    std::snprintf(text, sizeof text, "%zu contacts do not locate the object (%s: a shift of %.1f mm leaves them %.1f mm RMS off its surface)",
                  points.size(), why, fit.shift * 1e3, fit.fitted_rms * 1e3);
    l.why = text;
    return l;
  }
  l.pose = wrist * fit.object_in_hand;
  l.pose.translation().z() = given.translation().z();
  l.rms = fit.rms_after;
  return l;
}

}  // namespace

void GraspSequencer::regraspOrFail(Outcome outcome, const std::string& cause, const control::LoopSnapshot& s,
                                   std::int64_t now_ns, SequencerActions& out) {
  const int attempts = settings_.sequence.grasp_attempts;
  const std::string closing = attempts > 1 ? "closing " + std::to_string(attempt_) + " of " + std::to_string(attempts) + ": " : "";
  if (attempt_ >= attempts) return fail(outcome, closing + cause, now_ns, out);
  const Eigen::Isometry3d given = goal_.request->object.pose;
  const Located located = locateFromTouchingFingers(s, hand_.fingerCount(), *goal_.request->object.model, given);
  if (!located.why.empty()) return fail(outcome, closing + cause + "; not retried: " + located.why, now_ns, out);
  const Eigen::Isometry3d& found = located.pose;
  std::shared_ptr<const config::PlanRequest> request;
  std::shared_ptr<const config::PlannedGrasp> moved;
  try {
    request = std::make_shared<config::PlanRequest>(config::relocatedRequest(*goal_.request, found, "located object"));
    if (goal_.plan) moved = std::make_shared<config::PlannedGrasp>(config::relocatedPlan(*goal_.plan, given, found, "located object"));
  } catch (const online::InvalidInput& e) {
    return fail(outcome, closing + cause + "; not retried: " + e.what(), now_ns, out);
  }
  const double shift = (found.translation() - given.translation()).norm();
  record_attempts_.push_back(config::Json{{"closing", attempt_},
                                          {"outcome", std::string(toString(outcome))},
                                          {"cause", cause},
                                          {"object_pose", config::poseJson(given)},
                                          {"located_pose", config::poseJson(found)},
                                          {"located_from_contacts", located.contacts},
                                          {"shift_m", shift},
                                          {"contact_rms_after_m", located.rms}});
  char text[200];
  std::snprintf(text, sizeof text, "; the object located %.1f mm from its pose by %zu contacts (%.1f mm RMS off its surface): re-opening to %s it there",
                shift * 1e3, located.contacts, located.rms * 1e3, goal_.plan ? "move the supplied plan to" : "re-plan");
  out.events.push_back(closing + std::string(toString(outcome)) + ": " + cause + text);
  ++attempt_;
  goal_.request = request;
  if (goal_.plan) goal_.plan = moved;
  replanned_ = moved;  // a supplied plan is there at once; a planned one comes from the worker
  enter(GraspState::Planning, now_ns, out);
  out.arm.kind = ArmRequest::Kind::Hold;
  // Open all fingers together, as they closed, so that none pushes the object on its own.
  commandLoop(control::HandMode::MoveTo, preshape_, settings_.limits.opening_speed, out);
  out.loop->synchronized = true;
  if (!goal_.plan) {
    out.plan_request = goal_.request;
    out.plan_goal = ++plan_counter_;
  }
}

void GraspSequencer::onRegraspBackOut(const SequencerInputs& in, SequencerActions& out) {
  const control::LoopSnapshot& s = *in.loop;
  if (phase_ == 0 && handAt(preshape_, s)) {
    phase_ = 1;
    commandArm(pregrasp_, true, out);
  } else if (phase_ == 1 && armAt(pregrasp_, s)) {
    phase_ = 2;
  }
  if (phase_ == 2 && replanned_) {
    start_wrist_ = wrist_;
    startPlan(std::exchange(replanned_, nullptr), in.now_ns, out);
    if (state_ == GraspState::Reaching) reached_grasp_ = false;
    return;
  }
  if (timedOut(settings_.timeouts.planning, in.now_ns))
    fail(Outcome::Timeout, phase_ < 2 ? "PLANNING: the hand did not re-open and back out in time for closing " + std::to_string(attempt_)
                                      : "PLANNING: the re-plan for closing " + std::to_string(attempt_) + " took longer than its time-out",
         in.now_ns, out);
}

}  // namespace graspd::sequencer
