// `graspctl plan`: running the planner and writing the plan; see plan_command.hpp.
#include "plan_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <ostream>

#include "plan_svg.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::graspctl {

using namespace graspd::planner;
using namespace graspd::config;

namespace {

Json positionJson(const Eigen::Vector3d& p) {
  return vectorJson(p);
}

Json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return Json{{"position", positionJson(pose.translation())},
              {"orientation", Json::array({q.w(), q.x(), q.y(), q.z()})}};
}

Json stageJson(const StageResult& s) {
  return Json{{"rhc_satisfied", s.meets_hand_constraints},
              {"force_closed", s.force_closed},
              {"q_distance", s.q_distance},
              {"compatibility_index", s.compatibility},
              {"d_prime", s.d_prime},
              {"evaluations", s.evaluations},
              {"seconds", s.seconds},
              {"solver_status", std::string(toString(s.solver_status))}};
}

Json jointAnglesJson(const config::PlanRequest& r, const Eigen::VectorXd& v) {
  const HandModel& hand = r.hand.model;
  Json out = Json::object();
  for (int f = 0; f < hand.fingerCount(); ++f) {
    Json finger = Json::object();
    for (int k = 0; k < hand.fingers[f].actuated_count; ++k)
      finger[r.hand.joints[k].name] = v[hand.jointOffset(f) + k] * online::kDegreesPerRadian;
    out[hand.finger_names[f]] = finger;
  }
  return out;
}

// task.torque_margin's check (planner/held_forces.hpp): null when no posture reached it (the
// search ended before one was robust).
Json heldForcesJson(const config::PlanRequest& r, const StageResult& fin) {
  if (!fin.held) return Json(nullptr);
  const HeldForcesVerdict& h = *fin.held;
  Json out{{"held", h.held}, {"torque_margin", *r.task->torque_margin}, {"contact_uncertainty", r.task->contact_uncertainty}};
  if (h.held) {
    out["sum_normal_force"] = h.sum_normal_force;
    out["torque_fraction"] = h.torque_fraction;  // of the limits times the margin
    out["tightest_joint"] = h.tightest_joint;
  } else {
    out["failed_state"] = h.failed_state;
    out["reason"] = h.reason;
  }
  return out;
}

}  // namespace

config::PlanRequest readRequestArgument(const std::string& path) {
  if (path != "-") return config::readPlanRequest(path);
  const std::string text((std::istreambuf_iterator<char>(std::cin)),
                         std::istreambuf_iterator<char>());
  return config::parsePlanRequestText(text, "stdin", std::filesystem::current_path().string());
}

Json planJson(const config::PlanRequest& r, const PlannedGrasp& plan) {
  const PlanResult& res = plan.result;
  const StageResult& fin = res.final();
  const HandModel& hand = r.hand.model;
  Json out;
  out["feasible"] = res.feasible;
  out["robust"] = res.robust;
  out["failed_constraint"] = res.failed ? Json(std::string(toString(*res.failed))) : Json(nullptr);
  out["failure"] = res.failure;
  out["hand"] = r.hand_path;
  out["joint_angles_deg"] = jointAnglesJson(r, fin.posture);
  out["wrist_pose"] = poseJson(plan.wrist_in_world);
  Json contacts = Json::array();
  for (int f = 0; f < hand.fingerCount(); ++f) {
    Json deviated = Json::array();
    for (int s = 0; s < plan.deviated[f].cols(); ++s)
      deviated.push_back(positionJson(plan.deviated[f].col(s)));
    Json contact{{"finger", hand.finger_names[f]},
                 {"position", positionJson(plan.contacts.col(f))},
                 {"normal", positionJson(plan.normals.col(f))}};
    const auto k = static_cast<std::size_t>(f);
    if (k < plan.pad_tilt.size())  // the pad's tilt off the contact normal; null: no pad known
      contact["pad_tilt_deg"] = std::isnan(plan.pad_tilt[k]) ? Json(nullptr) : Json(plan.pad_tilt[k] * online::kDegreesPerRadian);
    contact["deviated"] = deviated;
    contacts.push_back(contact);
  }
  out["contacts"] = contacts;
  out["contact_radius"] = plan.contact_radius;  // m: the fingertip sphere the contacts are on (0: tips)
  out["frame"] = "world: wrist pose, contacts, normals and deviated points; object pose as given";
  out["object"] = Json{{"shape", std::string(r.object.shape())},
                       {"dimensions", config::dimensionsJson(r.object.dimensions)},
                       {"pose", poseJson(r.object.pose)}};
  const auto& wrench = r.settings.problem.wrench;
  out["friction"] = wrench.friction;
  out["cone_edges"] = wrench.cone_edges;
  out["center"] = positionJson(r.object.pose * wrench.center);
  out["torque_scale"] = *wrench.torque_scale;
  out["force_closure"] = fin.force_closed;
  out["q_distance"] = fin.q_distance;
  out["q_set"] = r.task ? "task" : "regular_simplex";
  out[r.task ? "task_margin" : "d_prime"] = fin.d_prime;
  out["compatibility_index"] = fin.compatibility;
  out["deviation_radius"] = r.settings.problem.deviation_radius;
  out["deviation_radius_source"] = std::string(config::toString(r.deviation_source));
  out["deviated_points"] = r.settings.problem.deviated_points;
  out["joint_error_deg"] = r.joint_error * online::kDegreesPerRadian;
  if (r.task) {
    // d_Q⁻ ≤ −1 means the grasp force F_G already holds every disturbance of the task.
    out["task"] = Json{{"grasp_force", r.task->set.grasp_force},
                       {"q_padding", r.task->set.padding},
                       {"states", r.task->gravity.size()},
                       {"disturbances", r.task->set.wrenches.cols()},
                       {"center_of_mass_uncertainty", r.task->center_of_mass_uncertainty},
                       {"held_by_grasp_force", fin.q_distance <= -1.0}};
    if (r.task->torque_margin) out["task"]["held_forces"] = heldForcesJson(r, fin);
  }
  double stage2_seconds = res.stage2 ? res.stage2->seconds : 0.0;
  out["stage_times_s"] =
      Json{{"stage1", res.stage1.seconds}, {"stage2", stage2_seconds}, {"total", plan.seconds}};
  Json active = Json::array();
  for (ConstraintFamily c : res.active) active.push_back(std::string(toString(c)));
  out["active_constraints"] = active;
  out["constraint_residuals"] = Json{{"fingertip_on_surface_m", fin.constraints.surface},
                                     {"no_penetration_m", fin.constraints.penetration},
                                     {"abduction_order_rad", fin.constraints.abduction},
                                     {"joint_limits_rad", fin.constraints.joint_limits}};
  Json stages = Json{{"closing", stageJson(res.closing)}, {"stage1", stageJson(res.stage1)}};
  if (res.stage2) stages["stage2"] = stageJson(*res.stage2);
  out["stages"] = stages;
  out["optimizer"] = Json{{"seed", r.settings.rng_seed},
                          {"starts", r.settings.starts},
                          {"start_used", res.start},
                          {"rounds_run", res.rounds},
                          {"stage2_attempts_run", res.stage2_attempts},
                          {"time_budget_s", r.settings.time_budget},
                          {"time_budget_spent", res.time_budget_spent},
                          {"threads", r.settings.threads},
                          {"objective", std::string(toString(r.settings.objective))},
                          {"force_closure_margin", r.settings.problem.force_closure_margin},
                          {"d_prime_margin", r.settings.problem.d_prime_margin},
                          {"compatibility_damping", r.settings.problem.compatibility_damping}};
  return out;
}

void writePlanTable(const config::PlanRequest& r, const PlannedGrasp& plan, std::ostream& out) {
  const PlanResult& res = plan.result;
  const StageResult& fin = res.final();
  const HandModel& hand = r.hand.model;
  char line[200];
  std::snprintf(line, sizeof line, "%s, %s, %s: d_Q = %.4f, %s = %.5f, c = %.1f, %.2f s\n",
                res.feasible ? "feasible" : "NOT feasible",
                fin.force_closed ? "force closed" : "not force closed",
                res.robust ? "robust" : "NOT robust", fin.q_distance, r.task ? "task margin" : "D'",
                fin.d_prime, fin.compatibility, plan.seconds);
  out << line;
  if (!res.feasible) out << "failed: " << res.failure << "\n";
  std::snprintf(line, sizeof line, "%-10s", "finger");
  out << line;
  for (const auto& j : r.hand.joints) {
    std::snprintf(line, sizeof line, " %12s", (j.name + " deg").c_str());
    out << line;
  }
  out << "   contact (world, mm)\n";
  for (int f = 0; f < hand.fingerCount(); ++f) {
    std::snprintf(line, sizeof line, "%-10s", hand.finger_names[f].c_str());
    out << line;
    for (int k = 0; k < hand.fingers[f].actuated_count; ++k) {
      std::snprintf(line, sizeof line, " %12.1f", fin.posture[hand.jointOffset(f) + k] * online::kDegreesPerRadian);
      out << line;
    }
    const Eigen::Vector3d c = plan.contacts.col(f) * 1e3;
    std::snprintf(line, sizeof line, "   (%.1f, %.1f, %.1f)\n", c.x(), c.y(), c.z());
    out << line;
  }
  const Eigen::Vector3d p = plan.wrist_in_world.translation() * 1e3;
  const Eigen::Quaterniond q(plan.wrist_in_world.linear());
  std::snprintf(line, sizeof line,
                "wrist: position (%.1f, %.1f, %.1f) mm, orientation (w %.4f, x %.4f, y %.4f, z "
                "%.4f)\n",
                p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z());
  out << line;
}

int runPlan(const std::string& request_path, std::ostream& out, std::ostream& err,
            const PlanOutputOptions& options) {
  try {
    const config::PlanRequest request = readRequestArgument(request_path);
    const PlannedGrasp plan = planRequest(request);
    if (options.svg_path) {
      std::ofstream svg(*options.svg_path);
      if (!svg) {
        err << "graspctl plan: " << *options.svg_path << ": cannot write file\n";
        return 1;
      }
      writePlanSvg(request, plan, svg);
    }
    if (options.table)
      writePlanTable(request, plan, out);
    else
      out << planJson(request, plan).dump(2) << "\n";
    return plan.result.feasible ? 0 : 3;
  } catch (const InvalidInput& e) {
    err << "graspctl plan: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace graspd::graspctl
