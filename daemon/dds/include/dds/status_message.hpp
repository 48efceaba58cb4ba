// StatusMessage: graspd's state as a graspd::GraspStatus, and a force solution as a
// graspd::GraspForces (graspd.idl).
//
//   status: the sequencer's side (state, goal, outcome, cause, task state, loop statistics) from
//     GraspService::status(), the loop's side (contacts, angles, motor commands, torques, stamp)
//     from the loop's own snapshot, so a 1 kHz status carries 1 kHz data. A finger's tactile
//     point is in {H}; the status places it in {W} with the arm's measured pose ({H} in {W}).
//     normal_force is f·n of the last applied force solution (0 before one).
//   forces: per contact the measured point, normal and the nominal force in {H}, the margin
//     μ′·f_n − ‖f_t‖ inside the reduced cone, and the joint torques J_iᵀ f_i.
//
// Publisher thread; allocates (strings, sequences): not for the control loop.
#pragma once

#include <string>
#include <vector>

#include "control/loop_interface.hpp"
#include "graspd.h"
#include "planner_online/hand_model.hpp"
#include "service/grasp_service.hpp"
#include "worker/held_grasp_forces.hpp"

namespace graspd::dds {

struct Refusal {
  std::string id, reason;  // the last refused goal or command
  std::uint32_t count = 0;
};

graspd::GraspStatus statusMessage(const service::ServiceStatus& status, const control::LoopSnapshot& loop,
                                  const online::HandModel& hand, const std::vector<double>& normal_forces,
                                  const Refusal& refusal);

graspd::GraspForces forcesMessage(const std::string& goal_id, int task_state, const worker::ForceAnswer& answer,
                                  const online::HandModel& hand);

// f·n per finger of an applied solution (zeros for a solution not applied).
std::vector<double> normalForces(const worker::ForceAnswer& answer, int fingers);

}  // namespace graspd::dds
