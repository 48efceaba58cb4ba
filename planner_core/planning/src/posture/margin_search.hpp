// The margin search of stage 2 (internal to planner, posture/): where D′ jumps (the hull's
// facets change as contacts slide) SLSQP's model of it breaks down, so a (1+1) evolution
// strategy climbs through the jumps —
//
//   y = polish( clamp( x + P (σ · s ∘ ξ) ) ),   ξ ~ N(0, I),   P = I − Jᵀ(JJᵀ)⁻¹J
//
// with J the surface constraints' Jacobian at x (so the fingertips stay on the surface to first
// order) and s the per-variable scales of MarginSearchSettings; y replaces x when it meets the
// RHC and force closure and raises the smallest margin term, and σ grows on a success and
// shrinks on a failure. Deterministic: the same rng_seed, the same search.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "planner/posture_optimizer.hpp"

namespace graspd::planner {

struct MarginSearch {
  PostureProblem& problem;
  const Eigen::VectorXd& lower;
  const Eigen::VectorXd& upper;
  const PostureSolverSettings& settings;
  const CancelToken& cancel;  // looked at before every trial

  // Up to `steps` trials from x until the margin reaches `target`; x becomes the best posture
  // found. Returns TargetReached or MarginSearchExhausted; adds the trials to `evaluations`.
  SolverStatus raise(Eigen::VectorXd& x, double target, int steps, std::uint64_t rng_seed,
                     int& evaluations) const;
};

}  // namespace graspd::planner
