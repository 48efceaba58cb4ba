// Names of the sequencer's states and outcomes; see grasp_state.hpp.
#include "sequencer/grasp_state.hpp"

namespace graspd::sequencer {

std::string_view toString(GraspState state) noexcept {
  switch (state) {
    case GraspState::Idle: return "IDLE";
    case GraspState::Planning: return "PLANNING";
    case GraspState::Reaching: return "REACHING";
    case GraspState::Closing: return "CLOSING";
    case GraspState::Contact: return "CONTACT";
    case GraspState::Force: return "FORCE";
    case GraspState::Holding: return "HOLDING";
    case GraspState::Task: return "TASK";
    case GraspState::Release: return "RELEASE";
    case GraspState::Abort: return "ABORT";
    case GraspState::Fault: return "FAULT";
    case GraspState::Held: return "HELD";
  }
  return "UNKNOWN";
}

std::string_view toString(Outcome outcome) noexcept {
  switch (outcome) {
    case Outcome::None: return "none";
    case Outcome::Succeeded: return "succeeded";
    case Outcome::Aborted: return "aborted";
    case Outcome::PlanInfeasible: return "plan_infeasible";
    case Outcome::PlanRejected: return "plan_rejected";
    case Outcome::Timeout: return "timeout";
    case Outcome::FingerMissed: return "finger_missed";
    case Outcome::ContactOutsideRegion: return "contact_outside_region";
    case Outcome::ForceInfeasible: return "force_infeasible";
    case Outcome::ObjectLost: return "object_lost";
    case Outcome::Fault: return "fault";
  }
  return "unknown";
}

}  // namespace graspd::sequencer
