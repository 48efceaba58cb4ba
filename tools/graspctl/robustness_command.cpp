// `graspctl robustness`; see robustness_command.hpp.
#include "robustness_command.hpp"

#include <chrono>
#include <cstdio>
#include <numbers>
#include <ostream>

#include "plan_command.hpp"
#include "planner/grasp_robustness.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::graspctl {

using namespace graspd::planner;
using namespace graspd::config;

namespace {

Json resultJson(const RobustnessResult& r, double seconds) {
  return Json{
      {"samples", r.samples},
      {"force_closed", r.force_closed},
      {"probability_force_closed", r.probability},
      {"q_distance", Json{{"min", r.q_min},
                          {"p05", r.q_p05},
                          {"median", r.q_median},
                          {"mean", r.q_mean},
                          {"p95", r.q_p95},
                          {"max", r.q_max}}},
      {"contact_shift_m", Json{{"mean", r.mean_contact_shift}, {"max", r.max_contact_shift}}},
      {"missed_contacts", r.missed_contacts},
      {"seconds", seconds}};
}

}  // namespace

int runRobustness(const std::string& request_path, std::ostream& out, std::ostream& err,
                  const RobustnessOptions& options) {
  if (options.samples < 1 || options.samples > kMaxRobustnessSamples) {  // before the plan is made
    err << "graspctl robustness: --samples: expected 1 … " << kMaxRobustnessSamples << ", got " << options.samples << "\n";
    return 2;
  }
  try {
    const config::PlanRequest request = readRequestArgument(request_path);
    RobustnessSettings settings;
    settings.samples = options.samples;
    settings.rng_seed = options.rng_seed;
    settings.joint_error = options.joint_error_deg
                               ? *options.joint_error_deg * std::numbers::pi / 180.0
                               : request.joint_error;
    settings.friction_reduction =
        options.friction_reduction ? *options.friction_reduction : request.friction_reduction;
    settings.threads =
        request.settings.threads;  // the plan's workers; the study does not depend on it
    const PlannedGrasp plan = planRequest(request);
    HandPosture posture(request.hand.model);
    const auto& wrench = request.settings.problem.wrench;
    const QSet& q = request.settings.problem.q;

    std::vector<std::pair<std::string, const StageResult*>> postures;
    if (plan.result.stage2) postures.emplace_back("stage2", &*plan.result.stage2);
    postures.emplace_back("stage1_only", &plan.result.stage1_best);
    postures.emplace_back("closing", &plan.result.closing);

    Json studies = Json::object();
    char line[200];
    if (options.table) {
      std::snprintf(line, sizeof line,
                    "%d samples, joint error ±%.2f deg, friction in [%.3f, %.3f], plan %s\n",
                    settings.samples, settings.joint_error * 180.0 / std::numbers::pi,
                    wrench.friction / settings.friction_reduction, wrench.friction,
                    plan.result.feasible ? "feasible" : "NOT feasible");
      out << line << "posture        P(force closed)   d_Q p05     median     p95   nominal d_Q\n";
    }
    for (const auto& [name, stage] : postures) {
      const auto t0 = std::chrono::steady_clock::now();
      const RobustnessResult r =
          graspRobustness(posture, *request.object.model, stage->posture, wrench, q, settings);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      Json entry = resultJson(r, s);
      entry["nominal_q_distance"] = stage->q_distance;
      entry["nominal_force_closed"] = stage->force_closed;
      studies[name] = entry;
      if (options.table) {
        std::snprintf(line, sizeof line, "%-13s  %15.4f   %8.4f  %8.4f  %8.4f   %8.4f\n",
                      name.c_str(), r.probability, r.q_p05, r.q_median, r.q_p95, stage->q_distance);
        out << line;
      }
    }
    if (!options.table) {
      Json doc{{"plan_feasible", plan.result.feasible},
               {"samples", settings.samples},
               {"seed", settings.rng_seed},
               {"joint_error_deg", settings.joint_error * 180.0 / std::numbers::pi},
               {"friction", Json{{"planned", wrench.friction},
                                 {"lowest", wrench.friction / settings.friction_reduction}}},
               {"q_set", request.task ? "task" : "regular_simplex"},
               {"postures", studies}};
      out << doc.dump(2) << "\n";
    }
    return 0;
  } catch (const InvalidInput& e) {
    err << "graspctl robustness: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace graspd::graspctl
