// graspd's DDS messages as graspctl prints them; see message_text.hpp.
#include "message_text.hpp"

#include <cmath>
#include <cstdio>

namespace graspd::graspctl {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

config::Json vector3(const graspd::Vector3& v) { return config::Json::array({v.x(), v.y(), v.z()}); }

config::Json pose(const graspd::Pose3& p) {
  const graspd::Quaternion& q = p.orientation();
  return {{"position", vector3(p.position())}, {"orientation", config::Json::array({q.w(), q.x(), q.y(), q.z()})}};
}

std::string format(const char* fmt, double a, double b = 0.0) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, a, b);
  return text;
}

}  // namespace

config::Json statusJson(const graspd::GraspStatus& s) {
  config::Json fingers = config::Json::array();
  for (const graspd::FingerStatus& f : s.fingers())
    fingers.push_back({{"finger", f.finger()},
                       {"contact", f.contact()},
                       {"point_valid", f.point_valid()},
                       {"contact_point", vector3(f.contact_point())},
                       {"normal_force", f.normal_force()}});
  const graspd::LoopStatistics& l = s.loop();
  return {{"type", "status"},
          {"goal_id", s.goal_id()},
          {"state", s.state()},
          {"outcome", s.outcome()},
          {"cause", s.cause()},
          {"task_state", s.task_state()},
          {"refused_id", s.refused_id()},
          {"refusal", s.refusal()},
          {"refusals", s.refusals()},
          {"record", s.record()},
          {"fingers", fingers},
          {"joint_angles", s.joint_angles()},
          {"motor_commands", s.motor_commands()},
          {"joint_torques", s.joint_torques()},
          {"loop",
           {{"wake_latency_p99", l.wake_latency_p99()},
            {"wake_latency_max", l.wake_latency_max()},
            {"execution_p99", l.execution_p99()},
            {"overruns", l.overruns()},
            {"cycles", l.cycles()}}},
          {"stamp_ns", s.stamp_ns()}};
}

config::Json planJson(const graspd::GraspPlan& p) {
  config::Json contacts = config::Json::array();
  for (const graspd::PlannedContact& c : p.contacts()) {
    config::Json deviated = config::Json::array();
    for (const graspd::Vector3& d : c.deviated()) deviated.push_back(vector3(d));
    contacts.push_back({{"finger", c.finger()}, {"position", vector3(c.position())}, {"normal", vector3(c.normal())},
                        {"deviated", deviated}});
  }
  return {{"type", "plan"},
          {"goal_id", p.goal_id()},
          {"feasible", p.feasible()},
          {"failure", p.failure()},
          {"joint_angles", p.joint_angles()},
          {"wrist_pose", pose(p.wrist_pose())},
          {"contacts", contacts},
          {"q_distance", p.q_distance()},
          {"margin", p.margin()},
          {"compatibility", p.compatibility()},
          {"stage1_time", p.stage1_time()},
          {"stage2_time", p.stage2_time()}};
}

config::Json forcesJson(const graspd::GraspForces& f) {
  config::Json contacts = config::Json::array();
  for (const graspd::ContactForce& c : f.contacts())
    contacts.push_back({{"finger", c.finger()}, {"point", vector3(c.point())}, {"normal", vector3(c.normal())},
                        {"force", vector3(c.force())}, {"margin", c.margin()}});
  return {{"type", "forces"},
          {"goal_id", f.goal_id()},
          {"task_state", f.task_state()},
          {"feasible", f.feasible()},
          {"reason", f.reason()},
          {"contacts", contacts},
          {"joint_torques", f.joint_torques()},
          {"normal_force_sum", f.normal_force_sum()},
          {"reduced_friction", f.reduced_friction()},
          {"worst_cone_violation", f.worst_cone_violation()},
          {"wrench_count", f.wrench_count()},
          {"solve_time", f.solve_time()},
          {"contact_stamp_ns", f.contact_stamp_ns()}};
}

std::string stateLine(const graspd::GraspStatus& s) {
  std::string line = s.state();
  if (!s.goal_id().empty()) line += " " + s.goal_id();
  if (s.state() == "TASK") line += " state " + std::to_string(s.task_state());
  if (s.outcome() != "none" && !s.outcome().empty()) line += ": " + s.outcome();
  if (!s.cause().empty()) line += " (" + s.cause() + ")";
  return line;
}

std::string liveLine(const graspd::GraspStatus& s) {
  std::string line = s.state();
  for (const graspd::FingerStatus& f : s.fingers())
    line += " | " + f.finger() + (f.contact() ? " *" : "  ") + format("%4.1f N", f.normal_force());
  line += " | q°";
  for (double q : s.joint_angles()) line += format(" %.0f", q * kRadToDeg);
  line += " | loop p99 " + format("%.0f µs, max %.0f µs", s.loop().wake_latency_p99() * 1e6, s.loop().wake_latency_max() * 1e6);
  return line;
}

std::string forcesLine(const graspd::GraspForces& f) {
  std::string line = "forces, task state " + std::to_string(f.task_state()) + ": ";
  if (!f.feasible()) return line + "NOT applied (" + f.reason() + ")";
  line += format("Σf_n %.2f N, μ' %.3f", f.normal_force_sum(), f.reduced_friction()) +
          format(", %.0f wrenches, solved in %.2f ms;", static_cast<double>(f.wrench_count()), f.solve_time() * 1e3);
  for (const graspd::ContactForce& c : f.contacts()) {
    const graspd::Vector3& v = c.force();
    const double fn = v.x() * c.normal().x() + v.y() * c.normal().y() + v.z() * c.normal().z();
    line += " " + c.finger() + format(" %.2f N (margin %.2f)", fn, c.margin());
  }
  double largest = 0.0;
  std::size_t at = 0;
  for (std::size_t j = 0; j < f.joint_torques().size(); ++j)
    if (std::abs(f.joint_torques()[j]) > largest) {
      largest = std::abs(f.joint_torques()[j]);
      at = j;
    }
  if (!f.joint_torques().empty()) line += format("; largest joint torque %.3f N·m (joint %.0f)", largest, static_cast<double>(at));
  return line;
}

}  // namespace graspd::graspctl
