// `graspctl robustness`: plans a request (plan_request.hpp) and runs the Monte Carlo study of
// grasp_robustness.hpp on the result — joint errors uniform in ±joint_error, μ uniform in
// [μ/k, μ] — for the final posture and, for comparison, what stage 1 alone answers (its best
// d_Q over all starts) and the naive closing posture the plan started from. See
// docs/robustness.md.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace graspd::graspctl {

struct RobustnessOptions {
  int samples = 10000;
  std::uint64_t rng_seed = 1;                // --seed
  std::optional<double> joint_error_deg;     // default: the request's uncertainty
  std::optional<double> friction_reduction;  // default: the request's (k ≥ 1)
  bool table = false;
};

// Returns 0 when the study ran (whatever the plan's feasibility), 1 on bad input.
int runRobustness(const std::string& request_path, std::ostream& out, std::ostream& err,
                  const RobustnessOptions& options);

}  // namespace graspd::graspctl
