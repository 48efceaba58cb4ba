// MessageText: what graspctl prints of graspd's DDS messages (graspd.idl) — one JSON object per
// message for --json (JSON Lines: a field per IDL member, SI units as the IDL), and the short
// lines a person reads: a state change, the compact live line, a force solution, a goal's end.
// Degrees only here, at the edge: the live line shows joint angles in degrees.
#pragma once

#include <string>

#include "config/json_fields.hpp"
#include "graspd.h"

namespace graspd::graspctl {

config::Json statusJson(const graspd::GraspStatus& status);
// The per-device block as a table: device, state, age of the last sample, reconnects, decode
// errors by kind (those not zero) and the driver's fault text.
std::string deviceTable(const graspd::GraspStatus& status);
config::Json planJson(const graspd::GraspPlan& plan);
config::Json forcesJson(const graspd::GraspForces& forces);
// graspd/result as {"type": "goal_result", …} (graspctl goal's own last line is "result").
config::Json resultJson(const graspd::GraspResult& result);

// "PLANNING goal-7 task 0", with the outcome and cause once there is one.
std::string stateLine(const graspd::GraspStatus& status);
// The live line: contact flags, normal forces (N), joint angles per finger (°), loop p99/max.
std::string liveLine(const graspd::GraspStatus& status);
// "forces task 1: feasible, Σf_n 6.1 N, μ' 0.27, solved in 0.9 ms; thumb 1.2 N …" or the reason.
std::string forcesLine(const graspd::GraspForces& forces);
// "goal goal-7 ended in IDLE: aborted (abort command); record /var/lib/graspd/…".
std::string resultLine(const graspd::GraspResult& result);

}  // namespace graspd::graspctl
