// `graspctl forces`: parsing, solving, verifying and writing the answer.
#include "forces_command.hpp"

#include <chrono>
#include <cstdio>
#include <istream>
#include <ostream>

#include "config/force_problem_document.hpp"
#include "planner_online/force_optimizer.hpp"
#include "planner_online/force_verification.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::graspctl {

using namespace graspd::config;
// The online names by declaration, not a using-directive: the unity build joins this file with
// graspctl's other commands, where online::Vector3 beside the IDL's graspd::Vector3 (graspd.h)
// would be ambiguous.
using online::ForceConstraint;
using online::ForceOptimizer;
using online::ForceVerification;
using online::InvalidInput;
using online::RobustForceProblem;
using online::RobustForceResult;
using online::WrenchForces;
using online::verifyForces;

namespace {

Json constraintJson(const ForceConstraint& c) {
  return Json{{"kind", std::string(toString(c.kind))},
              {"contact", c.contact},
              {"index", c.index},
              {"wrench", c.wrench}};
}

void writeTable(const RobustForceProblem& p, const RobustForceResult& r, double elapsed_us,
                std::ostream& out) {
  char line[160];
  std::snprintf(line, sizeof line,
                "status %s, mu' = %.4f, largest sum of normal forces %.3f N, %d pivots, %.0f us\n",
                std::string(toString(r.status)).c_str(), r.reduced_friction, r.sum_normal_force,
                r.lp_iterations, elapsed_us);
  out << line;
  if (!r.feasible()) {
    out << r.reason << '\n';
    return;
  }
  std::vector<WrenchForces> per_wrench;
  for (Eigen::Index l = 0; l < r.contact_forces.cols(); ++l)
    per_wrench.push_back(wrenchForces(p, r, static_cast<int>(l)));
  out << "largest |joint torque| over " << per_wrench.size()
      << " wrenches, N*m (and the margin |dtau| at that wrench):\n";
  for (std::size_t i = 0; i < p.contacts.size(); ++i) {
    std::snprintf(line, sizeof line, "  contact %zu:", i);
    out << line;
    for (Eigen::Index k = 0; k < p.contacts[i].jacobian.cols(); ++k) {
      double worst = 0.0, margin = 0.0;
      for (const WrenchForces& w : per_wrench) {
        if (std::abs(w.torques[i][k]) > worst) {
          worst = std::abs(w.torques[i][k]);
          margin = w.torque_margins[i][k];
        }
      }
      std::snprintf(line, sizeof line, "  joint %ld %.3f (%.3f) / %.2f", static_cast<long>(k),
                    worst, margin, p.contacts[i].torque_limits[k]);
      out << line;
    }
    out << '\n';
  }
}

}  // namespace

int runForces(std::istream& in, std::ostream& out, std::ostream& err, ForcesOutput format) {
  Json document;
  try {
    document = Json::parse(in);
  } catch (const Json::exception& e) {
    err << "graspctl forces: input: not valid JSON (" << e.what() << ")\n";
    return 1;
  }
  try {
    const RobustForceProblem problem = parseForceProblem(document);
    ForceOptimizer optimizer;
    const auto start = std::chrono::steady_clock::now();
    const RobustForceResult r = optimizer.solve(problem);
    const double elapsed_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (format == ForcesOutput::Table) {
      writeTable(problem, r, elapsed_us, out);
      return 0;
    }

    Json o;
    o["feasible"] = r.feasible();
    o["status"] = std::string(toString(r.status));
    o["reduced_friction"] = r.reduced_friction;
    o["theta_max"] = r.theta_max;
    if (!r.feasible()) o["reason"] = r.reason;
    if (r.feasible()) {
      o["sum_normal_force"] = r.sum_normal_force;
      o["internal_force"] = vectorJson(r.internal_force);
      Json per = Json::array();
      for (Eigen::Index l = 0; l < r.contact_forces.cols(); ++l) {
        const WrenchForces w = wrenchForces(problem, r, static_cast<int>(l));
        Json binding = Json::array();  // active constraints whose worst case is this wrench
        for (const auto& c : r.active) {
          if (c.wrench == static_cast<int>(l)) binding.push_back(constraintJson(c));
        }
        Json forces = Json::array(), torques = Json::array(), torque_margins = Json::array();
        for (Eigen::Index i = 0; i < w.forces.cols(); ++i)
          forces.push_back(vectorJson(w.forces.col(i)));
        for (const auto& t : w.torques) torques.push_back(vectorJson(t));
        for (const auto& m : w.torque_margins) torque_margins.push_back(vectorJson(m));
        per.push_back({{"forces", forces},
                       {"torques", torques},
                       {"force_margins", vectorJson(w.force_margins)},
                       {"torque_margins", torque_margins},
                       {"sum_normal_force", w.sum_normal_force},
                       {"active_constraints", binding}});
      }
      o["per_wrench"] = per;
      Json active = Json::array();
      for (const auto& c : r.active) active.push_back(constraintJson(c));
      o["active_constraints"] = active;
      const ForceVerification v = verifyForces(problem, r);
      o["verification"] = {{"passed", v.passed()},
                           {"equilibrium_residual", v.worst_equilibrium_residual},
                           {"cone_violation", v.worst_cone_violation},
                           {"torque_violation", v.worst_torque_violation},
                           {"internal_force_spread", v.worst_internal_force_spread}};
    } else {
      Json conflicting = Json::array();
      for (const auto& c : r.conflicting) conflicting.push_back(constraintJson(c));
      o["conflicting_constraints"] = conflicting;
    }
    o["lp_iterations"] = r.lp_iterations;
    o["solve_time_us"] = elapsed_us;
    out << o.dump(2) << '\n';
    return 0;
  } catch (const InvalidInput& e) {
    err << "graspctl forces: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace graspd::graspctl
