// The grasp sequencer's states and outcomes (seed §6.1 steps 1–7, §7.2.2), with the names
// graspd reports (STATUS=, the grasp record, DDS). docs/faults.md lists every cause.
#pragma once

#include <cstdint>
#include <string_view>

namespace graspd::sequencer {

enum class GraspState : std::uint8_t {
  Idle,      // no goal; the hand and arm where the last grasp left them
  Planning,  // the offline planner runs on the worker
  Reaching,  // the hand opens, the arm goes to the pre-grasp pose, then to the grasp pose
  Closing,   // fingers toward the planned angles, each stopped by its own tactile contact
  Contact,   // the measured contacts are taken and checked against their regions
  Force,     // the worker solves the robust force LP for the measured contacts
  Holding,   // the flexible-joint law applies the forces; the arm lifts the object
  Task,      // the task states, the forces re-solved for each
  Release,   // the object put back, the hand opened, the arm retreats
  Abort,     // a goal ended early: back out safely (put down if held, open, retreat)
  Fault,     // a device or loop fault: hand held, arm stopped, waiting for a reset
  // An object may be in the hand (a reset after a fault that left it there, or a start-up whose
  // state file or tactile contacts say so): goals are refused until a release puts it down
  // where it was taken, or the operator confirms the hand is empty. The hand is never opened here.
  Held,
};
inline constexpr GraspState kLastGraspState = GraspState::Held;
std::string_view toString(GraspState state) noexcept;

enum class Outcome : std::uint8_t {
  None,                  // still running, or no goal yet
  Succeeded,             // held through every task state and released
  Aborted,               // an abort command
  PlanInfeasible,        // the planner found no posture meeting every constraint
  PlanRejected,          // the plan's wrist pose is outside the workspace, or the planner failed
  Timeout,               // a waiting state ran past its time-out
  FingerMissed,          // a finger reached its planned angle without contact
  ContactOutsideRegion,  // a measured contact lies outside its region around the planned point
  ForceInfeasible,       // no robust forces hold the object at the measured contacts
  ObjectLost,            // the object left the hand (contacts lost) before release
  Fault,                 // a device or loop fault (cause names it)
};
std::string_view toString(Outcome outcome) noexcept;

}  // namespace graspd::sequencer
