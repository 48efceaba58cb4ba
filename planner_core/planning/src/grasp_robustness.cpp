// Monte Carlo robustness of a posture; see grasp_robustness.hpp.
#include "planner/grasp_robustness.hpp"

#include <algorithm>
#include <cmath>
#include <random>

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

}  // namespace

RobustnessResult graspRobustness(HandPosture& posture, const ObjectShape& shape,
                                 const Eigen::VectorXd& v, const WrenchSpaceOptions& options,
                                 const QSet& q, const RobustnessSettings& settings) {
  if (settings.samples < 1) throw InvalidInput("samples", "must be ≥ 1");
  if (!(settings.joint_error >= 0.0)) throw InvalidInput("joint_error_deg", "must be ≥ 0");
  if (!(settings.friction_reduction >= 1.0))
    throw InvalidInput("friction_reduction", "must be ≥ 1 (μ is drawn from [μ/k, μ])");
  if (!options.torque_scale) throw InvalidInput("torque_scale", "must be set");
  if (!(settings.landing_distance >= 0.0))
    throw InvalidInput("landing_distance", "must be ≥ 0 (m)");
  const int fingers = posture.hand().fingerCount(), joints = posture.jointCount();
  posture.update(v);
  Matrix3X planned(3, fingers);
  for (int f = 0; f < fingers; ++f) planned.col(f) = shape.project(posture.tip(f));

  std::mt19937_64 rng(settings.rng_seed);
  std::uniform_real_distribution<double> error(-settings.joint_error, settings.joint_error);
  std::uniform_real_distribution<double> friction(options.friction / settings.friction_reduction,
                                                  options.friction);
  QDistanceSolver solver(q);
  WrenchSpaceOptions sample_options = options;
  std::vector<Contact> contacts;
  std::vector<double> values;
  values.reserve(settings.samples);
  RobustnessResult out;
  out.samples = settings.samples;
  double shift_sum = 0.0;
  Eigen::VectorXd x = v;
  int shifts = 0;
  for (int n = 0; n < settings.samples; ++n) {
    for (int k = 0; k < joints; ++k) x[k] = v[k] + error(rng);
    sample_options.friction = friction(rng);
    posture.update(x);
    contacts.clear();
    for (int f = 0; f < fingers; ++f) {
      const Vector3 tip = posture.tip(f);
      if (shape.signedDistance(tip) > settings.landing_distance) {
        ++out.missed_contacts;
        continue;
      }
      const Vector3 p = shape.project(tip);
      contacts.push_back({p, -shape.outwardNormal(p)});
      const double shift = (p - planned.col(f)).norm();
      shift_sum += shift;
      ++shifts;
      out.max_contact_shift = std::max(out.max_contact_shift, shift);
    }
    double d = 1.0;  // no grasp: as far from force closure as the study measures
    bool closed = false;
    if (static_cast<int>(contacts.size()) >= minimumContactsForForceClosure(options.model)) {
      const QDistanceResult r = solver.distance(
          buildPrimitiveWrenches(contacts, sample_options).wrenches, Vector6::Zero());
      if (r.solved) d = r.value;
      closed = r.solved && r.inside && d < 0.0;
    }
    values.push_back(d);
    if (closed) ++out.force_closed;
  }
  posture.update(v);
  out.probability = static_cast<double>(out.force_closed) / settings.samples;
  out.mean_contact_shift = shifts ? shift_sum / shifts : 0.0;
  double sum = 0.0;
  for (double d : values) sum += d;
  out.q_mean = sum / settings.samples;
  std::sort(values.begin(), values.end());
  out.q_min = values.front();
  out.q_max = values.back();
  out.q_p05 = quantile(values, 0.05);
  out.q_median = quantile(values, 0.5);
  out.q_p95 = quantile(values, 0.95);
  return out;
}

}  // namespace graspd::planner
