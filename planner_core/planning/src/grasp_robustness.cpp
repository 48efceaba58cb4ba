// Monte Carlo robustness of a posture; see grasp_robustness.hpp.
#include "planner/grasp_robustness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "planner/job_pool.hpp"
#include "planner/q_distance.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

namespace {

double quantile(const std::vector<double>& sorted, double p) {
  const double pos = p * (static_cast<double>(sorted.size()) - 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// What one sample found. Its fingers' shifts from the plan go to a column of their own (NaN
// for a finger that missed), so that the study's sums run in sample order whatever the threads.
struct SampleOutcome {
  double d = 1.0;
  bool closed = false;
};

// The random draws of every sample, made up front in one sequence so that a sample's draws do
// not depend on which worker evaluates it: joint errors (joints × samples), then μ.
struct SampleDraws {
  Eigen::MatrixXd joint_errors;
  Eigen::VectorXd friction;
};

SampleDraws drawSamples(const RobustnessSettings& settings, int joints, double mu) {
  std::mt19937_64 rng(settings.rng_seed);
  std::uniform_real_distribution<double> error(-settings.joint_error, settings.joint_error);
  std::uniform_real_distribution<double> friction(mu / settings.friction_reduction, mu);
  SampleDraws d{Eigen::MatrixXd(joints, settings.samples), Eigen::VectorXd(settings.samples)};
  for (int n = 0; n < settings.samples; ++n) {
    for (int k = 0; k < joints; ++k) d.joint_errors(k, n) = error(rng);
    d.friction[n] = friction(rng);
  }
  return d;
}

// One worker's own copies of what a sample changes.
struct SampleWorkspace {
  HandPosture posture;
  QDistanceSolver solver;
  WrenchSpaceOptions options;
  std::vector<Contact> contacts;
  Eigen::VectorXd x;
};

// Sample n: the joints perturbed, each fingertip landed on the surface (or missed), d_Q.
SampleOutcome evaluateSample(SampleWorkspace& w, const ObjectShape& shape, const Eigen::VectorXd& v,
                             const Matrix3X& planned, const SampleDraws& draws,
                             const RobustnessSettings& settings, int n,
                             Eigen::Ref<Eigen::VectorXd> shifts) {
  const int fingers = static_cast<int>(planned.cols());
  w.x = v;
  w.x.head(draws.joint_errors.rows()) += draws.joint_errors.col(n);
  w.options.friction = draws.friction[n];
  w.posture.update(w.x);
  w.contacts.clear();
  for (int f = 0; f < fingers; ++f) {
    const Vector3 tip = w.posture.tip(f);
    if (shape.signedDistance(tip) > settings.landing_distance) {
      shifts[f] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    const Vector3 p = shape.project(tip);
    w.contacts.push_back({p, -shape.outwardNormal(p)});
    shifts[f] = (p - planned.col(f)).norm();
  }
  SampleOutcome out;  // no grasp: d = 1, as far from force closure as the study measures
  if (static_cast<int>(w.contacts.size()) >= minimumContactsForForceClosure(w.options.model)) {
    const QDistanceResult r =
        w.solver.distance(buildPrimitiveWrenches(w.contacts, w.options).wrenches, Vector6::Zero());
    if (r.solved) out.d = r.value;
    out.closed = r.solved && r.inside && out.d < 0.0;
  }
  return out;
}

// Samples a job evaluates: fixed, so that the jobs (and the result) do not depend on threads.
constexpr int kSamplesPerJob = 250;

void summarise(const std::vector<SampleOutcome>& samples, const Eigen::MatrixXd& shifts,
               RobustnessResult& out) {
  double shift_sum = 0.0;
  int shift_count = 0;
  std::vector<double> values;
  values.reserve(samples.size());
  for (std::size_t n = 0; n < samples.size(); ++n) {
    for (Eigen::Index f = 0; f < shifts.rows(); ++f) {
      const double shift = shifts(f, static_cast<Eigen::Index>(n));
      if (std::isnan(shift)) {
        ++out.missed_contacts;
        continue;
      }
      shift_sum += shift;
      ++shift_count;
      out.max_contact_shift = std::max(out.max_contact_shift, shift);
    }
    values.push_back(samples[n].d);
    if (samples[n].closed) ++out.force_closed;
  }
  out.probability = static_cast<double>(out.force_closed) / out.samples;
  out.mean_contact_shift = shift_count ? shift_sum / shift_count : 0.0;
  double sum = 0.0;
  for (double d : values) sum += d;
  out.q_mean = sum / out.samples;
  std::sort(values.begin(), values.end());
  out.q_min = values.front();
  out.q_max = values.back();
  out.q_p05 = quantile(values, 0.05);
  out.q_median = quantile(values, 0.5);
  out.q_p95 = quantile(values, 0.95);
}

}  // namespace

RobustnessResult graspRobustness(HandPosture& posture, const ObjectShape& shape,
                                 const Eigen::VectorXd& v, const WrenchSpaceOptions& options,
                                 const QSet& q, const RobustnessSettings& settings) {
  if (settings.samples < 1 || settings.samples > kMaxRobustnessSamples)
    throw InvalidInput("samples", "must be 1 … " + std::to_string(kMaxRobustnessSamples) + " (several seeds for more), got " +
                                      std::to_string(settings.samples));
  if (!(settings.joint_error >= 0.0)) throw InvalidInput("joint_error_deg", "must be ≥ 0");
  if (!(settings.friction_reduction >= 1.0))
    throw InvalidInput("friction_reduction", "must be ≥ 1 (μ is drawn from [μ/k, μ])");
  if (!options.torque_scale) throw InvalidInput("torque_scale", "must be set");
  if (!(settings.landing_distance >= 0.0))
    throw InvalidInput("landing_distance", "must be ≥ 0 (m)");
  if (settings.threads < 0 || settings.threads > kMaxRobustnessThreads)
    throw InvalidInput("threads", "must be 0 (one per core) … " + std::to_string(kMaxRobustnessThreads));
  const int fingers = posture.hand().fingerCount(), joints = posture.jointCount();
  posture.update(v);
  Matrix3X planned(3, fingers);
  for (int f = 0; f < fingers; ++f) planned.col(f) = shape.project(posture.tip(f));
  const SampleDraws draws = drawSamples(settings, joints, options.friction);

  JobPool pool(settings.threads);
  std::vector<SampleWorkspace> workspaces(
      static_cast<std::size_t>(pool.threads()),
      SampleWorkspace{posture, QDistanceSolver(q), options, {}, Eigen::VectorXd()});
  std::vector<SampleOutcome> samples(static_cast<std::size_t>(settings.samples));
  Eigen::MatrixXd shifts(fingers, settings.samples);
  const int jobs = (settings.samples + kSamplesPerJob - 1) / kSamplesPerJob;
  pool.run(jobs, [&](int job, int worker) {
    SampleWorkspace& w = workspaces[static_cast<std::size_t>(worker)];
    const int end = std::min(settings.samples, (job + 1) * kSamplesPerJob);
    for (int n = job * kSamplesPerJob; n < end; ++n)
      samples[static_cast<std::size_t>(n)] =
          evaluateSample(w, shape, v, planned, draws, settings, n, shifts.col(n));
  });
  RobustnessResult out;
  out.samples = settings.samples;
  summarise(samples, shifts, out);
  return out;
}

}  // namespace graspd::planner
