// describeFault: a latched loop fault in words, from its FaultDetail — the device, the field,
// the joint or sensel, the value with its unit and the bound it broke; for a link, the driver's
// status and how long ago its last good sample came. What graspd reports as the fault's cause
// (docs/faults.md quotes the forms). The driver's own text (the PA10's fault code, the hand's
// fault frame, the CAN error class, the bridge's status) is added by the supervisor, which reads
// the driver's diagnostics.
//
// Supervisor side: allocates; never called by the control loop.
#pragma once

#include <string>
#include <vector>

#include "control/loop_interface.hpp"

namespace graspd::control {

// joint_names: one per hand joint ("index.flexion_1"), may be shorter (then "joint 4").
std::string describeFault(LoopFault fault, const FaultDetail& detail, const std::vector<std::string>& joint_names);

}  // namespace graspd::control
