// The settings of graspd's parts, taken from its configuration (daemon_config.hpp): one place
// that says which config key drives which setting of the loop, the worker and the sequencer.
#pragma once

#include <vector>

#include "config/daemon_config.hpp"
#include "control/control_loop.hpp"
#include "rt/thread_setup.hpp"
#include "sequencer/grasp_sequencer.hpp"
#include "worker/grasp_worker.hpp"

namespace graspd::service {

control::ControlLoopSettings loopSettings(const config::DaemonConfig& c);
rt::RealtimeSettings loopRealtime(const config::DaemonConfig& c);
worker::WorkerSettings workerSettings(const config::DaemonConfig& c);
// Per joint, JointLayout order: stiffness (N·m/rad) of the hand config (its torque limits:
// config::jointTorqueLimits).
std::vector<double> jointStiffness(const config::HandConfig& hand);
// What the force problem may ask of each joint: the loop's own bound, limits.torque_margin times
// the limit, so that forces the worker verified are never cut by the command limiter.
std::vector<double> forceTorqueLimits(const config::DaemonConfig& c);

}  // namespace graspd::service
