// TactileSimulation: Gaussian pressure at the inverse-mapped contact (see the header).
#include "mocks/tactile_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspd::mocks {

TactileSimulation::TactileSimulation(const online::FingertipCloud& cloud, TactileSimulationSettings settings,
                                     online::TactileGeometry geometry)
    : map_(cloud), settings_(std::move(settings)), geometry_(geometry), rng_(settings_.seed) {
  // Invert the eq. 6.1 table: a node's array position is the mean of the cells mapped to it;
  // a node no cell maps to takes the cell whose node lies nearest it.
  const int n = static_cast<int>(cloud.nodes.cols());
  std::vector<Eigen::Vector2d> sum(static_cast<std::size_t>(n), Eigen::Vector2d::Zero());
  std::vector<int> hits(static_cast<std::size_t>(n), 0);
  std::vector<Eigen::Vector2d> cells;
  constexpr double kStep = 0.25e-3;
  for (double y = 0.0; y <= 3 * geometry_.pitch_y + 1e-12; y += kStep)
    for (double x = 0.0; x <= 3 * geometry_.pitch_x + 1e-12; x += kStep) {
      const int node = map_.nodeFor(x, y);
      sum[static_cast<std::size_t>(node)] += Eigen::Vector2d(x, y);
      ++hits[static_cast<std::size_t>(node)];
      cells.emplace_back(x, y);
    }
  node_array_.assign(static_cast<std::size_t>(n), Eigen::Vector2d::Zero());
  for (int k = 0; k < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (hits[kk] > 0) {
      node_array_[kk] = sum[kk] / hits[kk];
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (const auto& cell : cells) {
      const double d = (cloud.nodes.col(k) - map_.nodePosition(map_.nodeFor(cell.x(), cell.y()))).squaredNorm();
      if (d < best) {
        best = d;
        node_array_[kk] = cell;
      }
    }
  }
  pressure_.assign(static_cast<std::size_t>(settings_.rows * settings_.cols), 0.0);
  sensels_.assign(pressure_.size(), 0);
}

Eigen::Vector2d TactileSimulation::arrayPosition(const Eigen::Vector3d& point) const {
  const auto& nodes = map_.cloud().nodes;
  Eigen::Index best = 0;
  (nodes.colwise() - point).colwise().squaredNorm().minCoeff(&best);
  return node_array_[static_cast<std::size_t>(best)];
}

void TactileSimulation::beginFrame() { std::fill(pressure_.begin(), pressure_.end(), 0.0); }

void TactileSimulation::addContact(int finger, const Eigen::Vector3d& point, double normal_force) {
  if (finger < 0 || finger >= static_cast<int>(settings_.regions.size()) || normal_force <= 0.0) return;
  const Eigen::Vector2d c = arrayPosition(point);
  const auto& region = settings_.regions[static_cast<std::size_t>(finger)];
  double weights[16];
  double total = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d a(i * geometry_.pitch_x, j * geometry_.pitch_y);
      weights[4 * j + i] = std::exp(-(a - c).squaredNorm() / (2 * settings_.spread * settings_.spread));
      total += weights[4 * j + i];
    }
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const auto cell = static_cast<std::size_t>((region.row0 + j) * settings_.cols + region.col0 + i);
      pressure_[cell] += settings_.counts_per_newton * normal_force * weights[4 * j + i] / total;
    }
}

void TactileSimulation::endFrame() {
  std::normal_distribution<double> noise(0.0, settings_.noise);
  for (std::size_t k = 0; k < pressure_.size(); ++k) {
    const double value = pressure_[k] + (settings_.noise > 0.0 ? noise(rng_) : 0.0);
    sensels_[k] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
  }
}

}  // namespace graspd::mocks
