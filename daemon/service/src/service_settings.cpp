// graspd's part settings from its configuration; see service_settings.hpp.
#include "service_settings.hpp"

namespace graspd::service {

control::ControlLoopSettings loopSettings(const config::DaemonConfig& c) {
  control::ControlLoopSettings s;
  s.period = 1.0 / c.loop.rate_hz;
  s.limits.motor_speed = c.limits.motor_speed;
  s.limits.torque_margin = c.limits.torque_margin;
  s.contact.detector.on_load = c.contact.on_load;
  s.contact.detector.off_load = c.contact.off_load;
  s.contact.detector.debounce_frames = c.contact.debounce_frames;
  s.contact.noise_floor = static_cast<std::uint8_t>(c.contact.noise_floor);
  s.contact.geometry.pitch_x = s.contact.geometry.pitch_y = c.contact.pitch;
  s.torque_residual_threshold = c.contact.torque_residual_threshold;
  s.force_ramp_time = c.sequence.force_ramp_time;
  s.stop_kept_deflection = c.contact.stop_kept_deflection;
  s.overrun_budget = c.loop.overrun_budget;
  s.overrun_drain = c.loop.overrun_drain;
  s.slip_distance = c.contact.slip_distance;
  s.lost_cycles = c.contact.lost_cycles;
  s.lost_torque_fraction = c.contact.lost_torque_fraction;
  s.samples.angle_tolerance = c.plausibility.joint_tolerance;
  s.samples.torque_range = c.hand.sensors.torque_range;
  s.samples.arm_joints = static_cast<int>(c.plausibility.arm_joint_limits.size());
  for (std::size_t j = 0; j < c.plausibility.arm_joint_limits.size(); ++j) {
    s.samples.arm_lower[j] = c.plausibility.arm_joint_limits[j].first;
    s.samples.arm_upper[j] = c.plausibility.arm_joint_limits[j].second;
  }
  for (int i = 0; i < 3; ++i) s.samples.workspace_center[static_cast<std::size_t>(i)] = c.limits.workspace_center[i];
  s.samples.workspace_reach = c.limits.workspace_radius + c.plausibility.workspace_margin;
  s.samples.quaternion_tolerance = c.plausibility.quaternion_tolerance;
  s.samples.tactile_rows = c.plausibility.tactile_rows;
  s.samples.tactile_cols = c.plausibility.tactile_cols;
  s.samples.tactile_max_count = c.plausibility.tactile_max_count;
  s.motor_tracking_error = c.hand.sensors.motor_tracking_error;
  s.link_tracking_error = c.hand.sensors.link_tracking_error;
  s.tracking_time = c.hand.sensors.tracking_time;
  return s;
}

rt::RealtimeSettings loopRealtime(const config::DaemonConfig& c) {
  rt::RealtimeSettings s;
  s.policy = c.loop.realtime == config::RealtimeRequirement::Require ? rt::RealtimePolicy::Require
                                                                     : rt::RealtimePolicy::Warn;
  s.priority = c.loop.priority;
  s.cpu = c.loop.cpu;
  s.lock_memory = c.loop.lock_memory;
  s.thread_name = "graspd_loop";
  return s;
}

worker::WorkerSettings workerSettings(const config::DaemonConfig& c) {
  worker::WorkerSettings s;
  s.poll_period = c.worker.poll_ms * 1e-3;
  s.loop_period = 1.0 / c.loop.rate_hz;
  s.resolve_distance = c.contact.resolve_distance;
  s.nice = c.worker.nice;
  return s;
}

std::vector<double> jointStiffness(const config::HandConfig& hand) {
  std::vector<double> out;
  for (int f = 0; f < hand.model.fingerCount(); ++f)
    for (int k = 0; k < hand.model.fingers[f].actuated_count; ++k) out.push_back(hand.joints[static_cast<std::size_t>(k)].stiffness);
  return out;
}

std::vector<double> forceTorqueLimits(const config::DaemonConfig& c) {
  std::vector<double> out = config::jointTorqueLimits(c.hand);
  for (double& limit : out) limit *= c.limits.torque_margin;
  return out;
}

}  // namespace graspd::service
