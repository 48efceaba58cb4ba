// Monte Carlo robustness of a planned posture: how often the grasp the hand really makes is
// still force closed when the joints miss their targets and the friction is lower than planned
// (the uncertainties of seed §5.3 and §4.3).
//
// Each sample perturbs every joint by an error uniform in ±joint_error (the wrist is exact, as
// the seed assumes for the PA10), draws μ uniform in [μ/k, μ], recomputes the fingertips
// through the kinematics and lands each on the object at its closest surface point (a finger
// closing onto the surface stops there) — unless the fingertip ends more than landing_distance
// outside the surface, when that finger misses — and evaluates d_Q(0, co(W)) with the plan's Q
// on the fingers that touch (fewer than the model needs: not force closed).
//
// Frames and units: {O}; angles rad; d_Q in primitive-wrench units (torque scale fixed).
#pragma once

#include <cstdint>
#include <vector>

#include "planner/object_shape.hpp"
#include "planner/online_types.hpp"
#include "planner/primitive_wrenches.hpp"
#include "planner/q_set.hpp"
#include "planner_online/hand_posture.hpp"

namespace graspd::planner {

// The most samples one study takes: its draws are kept up front (15 joint errors and 5 μ, about
// 160 B a sample: 160 MB at the bound), and 10^6 samples of the seed's plan take about 14 s on
// two cores. A larger study is several seeds.
inline constexpr int kMaxRobustnessSamples = 1'000'000;
// The most workers of a study's JobPool (0: one per core).
inline constexpr int kMaxRobustnessThreads = 256;

struct RobustnessSettings {
  int samples = 10000;  // 1 … kMaxRobustnessSamples
  double joint_error = 1.5 * 3.14159265358979323846 / 180.0;  // rad, half-width
  double friction_reduction = 1.0;                            // k ≥ 1
  std::uint64_t rng_seed = 1;      // random-number seed: the same seed, the same result
  double landing_distance = 0.01;  // m
  // Workers of the study's JobPool (0: one per core). The samples are drawn up front in one
  // sequence and evaluated in fixed batches, so the result is the same for every count.
  int threads = 1;
};

struct RobustnessResult {
  int samples = 0;
  int force_closed = 0;
  double probability = 0.0;  // force_closed / samples
  // Distribution of d_Q over the samples (negative: force closed).
  double q_min = 0.0, q_p05 = 0.0, q_median = 0.0, q_p95 = 0.0, q_max = 0.0, q_mean = 0.0;
  double mean_contact_shift = 0.0, max_contact_shift = 0.0;  // m, landed vs planned contacts
  int missed_contacts = 0;  // fingers that missed the object, over all samples
};

// `v`: the plan (HandPosture layout); `options`: the plan's friction, cone edges, centre and
// torque scale (must be set). Deterministic given the seed, whatever settings.threads. Throws
// InvalidInput, before anything is drawn, for samples outside 1 … kMaxRobustnessSamples,
// joint_error < 0, k < 1 or threads outside 0 … kMaxRobustnessThreads. `posture` is left at v.
RobustnessResult graspRobustness(HandPosture& posture, const ObjectShape& shape,
                                 const Eigen::VectorXd& v, const WrenchSpaceOptions& options,
                                 const QSet& q, const RobustnessSettings& settings);

}  // namespace graspd::planner
