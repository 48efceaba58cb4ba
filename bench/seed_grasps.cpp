// Benchmark inputs.
#include "seed_grasps.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "planner/q_distance.hpp"

namespace graspd::bench {

using namespace graspd::planner;

std::vector<Contact> seedCylinderContacts() {
  const double r = 0.0225;
  const double azimuth_deg[5] = {180, 20, 0, -12, -25};
  const double height[5] = {0.0, 0.03, 0.01, -0.01, -0.03};
  std::vector<Contact> contacts;
  for (int i = 0; i < 5; ++i) {
    const double a = azimuth_deg[i] * std::numbers::pi / 180.0;
    const Vector3 radial(std::cos(a), std::sin(a), 0.0);
    contacts.push_back({r * radial + Vector3(0, 0, height[i]), -radial});
  }
  return contacts;
}

WrenchSpaceOptions seedOptions() {
  WrenchSpaceOptions options;
  options.friction = 0.3;
  options.cone_edges = 8;
  options.torque_scale = 0.0375;
  return options;
}

std::vector<Contact> differentiableFiveContactGrasp() {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Vector3 axes(0.03, 0.035, 0.06);
  QDistanceSolver solver;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    std::vector<Contact> contacts;
    for (int i = 0; i < 5; ++i) {
      const Vector3 u = Vector3(normal(rng), normal(rng), normal(rng)).normalized();
      const Vector3 p = axes.cwiseProduct(u);
      contacts.push_back({p, -p.cwiseQuotient(axes.cwiseProduct(axes)).normalized()});
    }
    const QDistanceResult d = solver.distance(
        buildPrimitiveWrenches(contacts, seedOptions()).wrenches, Vector6::Zero(), true);
    if (d.inside && d.value < -1e-3 && d.differentiability == Differentiability::Differentiable)
      return contacts;
  }
  throw std::runtime_error("no differentiable force-closed grasp found");
}

}  // namespace graspd::bench
