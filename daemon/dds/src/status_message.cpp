// GraspStatus and GraspForces from graspd's own state; see status_message.hpp.
#include "dds/status_message.hpp"

#include <Eigen/Geometry>

#include "dds/vector_message.hpp"
#include "sequencer/grasp_motion.hpp"

namespace graspd::dds {

namespace {

std::vector<double> joints(const control::JointArray& a, int count) {
  return std::vector<double>(a.begin(), a.begin() + count);
}

graspd::LoopStatistics loopStatistics(const rt::TimingStats& wake, const rt::TimingStats& execution,
                                      std::uint64_t overruns, std::uint64_t cycles) {
  graspd::LoopStatistics l;
  l.wake_latency_p99(static_cast<double>(wake.p99_ns) * 1e-9);
  l.wake_latency_max(static_cast<double>(wake.max_ns) * 1e-9);
  l.execution_p99(static_cast<double>(execution.p99_ns) * 1e-9);
  l.overruns(overruns);
  l.cycles(cycles);
  return l;
}

// Bounded as the IDL says: the fault text cut at 256 bytes, at most 16 decode-error kinds.
graspd::DeviceHealth deviceHealth(const service::DeviceHealth& h) {
  graspd::DeviceHealth m;
  m.state(static_cast<graspd::DeviceState>(static_cast<int>(h.state)));
  m.sample_age(h.sample_age);
  m.reconnects(h.reconnects);
  m.worst_gap(h.worst_gap);
  m.fault(h.fault.substr(0, 256));
  for (std::size_t k = 0; k < h.decode_errors.size() && k < 16; ++k) {
    graspd::DecodeErrorCount e;
    e.kind(h.decode_errors[k].first.substr(0, 32));
    e.count(h.decode_errors[k].second);
    m.decode_errors().push_back(e);
  }
  return m;
}

}  // namespace

graspd::GraspStatus statusMessage(const service::ServiceStatus& s, const control::LoopSnapshot& loop,
                                  const online::HandModel& hand, const std::vector<double>& normal_forces,
                                  const Refusal& refusal) {
  graspd::GraspStatus m;
  m.goal_id(s.goal_id);
  m.state(std::string(sequencer::toString(s.state)));
  m.outcome(std::string(sequencer::toString(s.outcome)));
  m.cause(s.cause);
  m.task_state(s.task_state);
  m.refused_id(refusal.id);
  m.refusal(refusal.reason);
  m.refusals(refusal.count);
  const Eigen::Isometry3d hand_in_world = sequencer::fromWristPose(loop.arm.pose);
  const int fingers = std::min(hand.fingerCount(), loop.finger_count);
  for (int f = 0; f < fingers; ++f) {
    const control::FingerState& state = loop.fingers[static_cast<std::size_t>(f)];
    graspd::FingerStatus fs;
    fs.finger(hand.finger_names[static_cast<std::size_t>(f)]);
    fs.contact(state.contact);
    fs.point_valid(state.point_valid);
    if (state.point_valid)
      fs.contact_point(vectorMessage(hand_in_world * Eigen::Vector3d(state.point[0], state.point[1], state.point[2])));
    if (static_cast<std::size_t>(f) < normal_forces.size()) fs.normal_force(normal_forces[static_cast<std::size_t>(f)]);
    m.fingers().push_back(fs);
  }
  m.joint_angles(joints(loop.joint_position, loop.joint_count));
  m.motor_commands(joints(loop.motor_command, loop.joint_count));
  m.joint_torques(joints(loop.joint_torque, loop.joint_count));
  m.loop(loopStatistics(s.wake_latency, s.execution, s.overruns, s.cycles));
  m.stamp_ns(loop.time_ns);
  m.goal_loop(loopStatistics(s.goal_loop.wake_latency, s.goal_loop.execution, s.goal_loop.overruns, s.goal_loop.cycles));
  m.hand(deviceHealth(s.devices[0]));
  m.arm(deviceHealth(s.devices[1]));
  m.tactile(deviceHealth(s.devices[2]));
  return m;
}

std::vector<double> normalForces(const worker::ForceAnswer& a, int fingers) {
  std::vector<double> n(static_cast<std::size_t>(fingers), 0.0);
  if (!a.applied) return n;
  for (std::size_t f = 0; f < n.size() && f < a.forces.size() && f < a.normals.size(); ++f)
    n[f] = a.forces[f].dot(a.normals[f]);
  return n;
}

graspd::GraspForces forcesMessage(const std::string& goal_id, int task_state, const worker::ForceAnswer& a,
                                  const online::HandModel& hand) {
  graspd::GraspForces m;
  m.goal_id(goal_id);
  m.task_state(task_state);
  m.feasible(a.applied);
  m.reason(a.reason);
  for (std::size_t f = 0; f < a.forces.size() && f < a.points.size() && f < a.normals.size(); ++f) {
    graspd::ContactForce c;
    c.finger(f < hand.finger_names.size() ? hand.finger_names[f] : std::to_string(f));
    c.point(vectorMessage(a.points[f]));
    c.normal(vectorMessage(a.normals[f]));
    c.force(vectorMessage(a.forces[f]));
    const double fn = a.forces[f].dot(a.normals[f]);
    c.margin(a.reduced_friction * fn - (a.forces[f] - fn * a.normals[f]).norm());
    m.contacts().push_back(c);
  }
  for (const Eigen::VectorXd& t : a.torques) m.joint_torques().insert(m.joint_torques().end(), t.data(), t.data() + t.size());
  m.normal_force_sum(a.sum_normal_force);
  m.reduced_friction(a.reduced_friction);
  m.worst_cone_violation(a.worst_cone_violation);
  m.wrench_count(a.wrenches);
  m.solve_time(a.solve_seconds);
  m.contact_stamp_ns(a.contact_time_ns);
  return m;
}

}  // namespace graspd::dds
