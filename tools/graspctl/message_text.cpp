// graspd's DDS messages as graspctl prints them; see message_text.hpp.
#include "message_text.hpp"


#include "planner_online/degrees.hpp"
#include <cmath>
#include <cstdio>

namespace graspd::graspctl {

namespace {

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

config::Json loopJson(const graspd::LoopStatistics& l) {
  return {{"wake_latency_p99", l.wake_latency_p99()},
          {"wake_latency_max", l.wake_latency_max()},
          {"execution_p99", l.execution_p99()},
          {"overruns", l.overruns()},
          {"cycles", l.cycles()}};
}

const char* deviceStateName(graspd::DeviceState state) {
  switch (state) {
    case graspd::DEVICE_OK: return "ok";
    case graspd::DEVICE_STALE: return "stale";
    case graspd::DEVICE_FAULT: return "fault";
    case graspd::DEVICE_DISCONNECTED: return "disconnected";
  }
  return "unknown";
}

config::Json deviceJson(const graspd::DeviceHealth& d) {
  config::Json errors = config::Json::object();
  for (const graspd::DecodeErrorCount& e : d.decode_errors()) errors[e.kind()] = e.count();
  return {{"state", deviceStateName(d.state())},
          {"sample_age", d.sample_age()},
          {"reconnects", d.reconnects()},
          {"worst_gap", d.worst_gap()},
          {"fault", d.fault()},
          {"decode_errors", errors}};
}

}  // namespace

std::string deviceTable(const graspd::GraspStatus& s) {
  std::string out = "device   state         last sample  reconnects  decode errors / fault\n";
  for (const auto& [name, d] : {std::pair<const char*, const graspd::DeviceHealth*>{"hand", &s.hand()},
                                {"arm", &s.arm()}, {"tactile", &s.tactile()}}) {
    char line[96];
    const std::string age = d->sample_age() < 0.0 ? std::string("none") : format("%.1f ms", d->sample_age() * 1e3);
    std::snprintf(line, sizeof line, "%-8s %-13s %11s  %10llu  ", name, deviceStateName(d->state()), age.c_str(),
                  static_cast<unsigned long long>(d->reconnects()));
    std::string errors;
    for (const graspd::DecodeErrorCount& e : d->decode_errors())
      if (e.count() != 0) errors += (errors.empty() ? "" : ", ") + e.kind() + " " + std::to_string(e.count());
    out += line + (errors.empty() ? std::string("none") : errors) + (d->fault().empty() ? "" : "; " + d->fault()) + "\n";
  }
  return out;
}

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
          {"loop", loopJson(l)},
          {"goal_loop", loopJson(s.goal_loop())},
          {"devices", {{"hand", deviceJson(s.hand())}, {"arm", deviceJson(s.arm())}, {"tactile", deviceJson(s.tactile())}}},
          {"object_pose",
           {{"samples", s.object_poses()},
            {"refused", s.object_poses_refused()},
            {"source", s.object_pose_source()},
            {"age", s.object_pose_age()},
            {"refusal", s.object_pose_refusal()}}},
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
          {"contact_radius", p.contact_radius()},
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

config::Json resultJson(const graspd::GraspResult& r) {
  return {{"type", "goal_result"}, {"goal_id", r.goal_id()}, {"state", r.state()},   {"outcome", r.outcome()},
          {"cause", r.cause()},    {"record", r.record()},   {"flight_record", r.flight_record()}};
}

std::string resultLine(const graspd::GraspResult& r) {
  std::string line = "goal " + r.goal_id() + " ended in " + r.state() + ": " + r.outcome();
  if (!r.cause().empty()) line += " (" + r.cause() + ")";
  if (!r.record().empty()) line += "; record " + r.record();
  if (!r.flight_record().empty()) line += "; flight record " + r.flight_record();
  return line;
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
  for (double q : s.joint_angles()) line += format(" %.0f", q * online::kDegreesPerRadian);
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
