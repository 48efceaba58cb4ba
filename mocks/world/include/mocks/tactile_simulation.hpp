// TactileSimulation: what the Tekscan sheet reads. Each fingertip's 4 × 4 region (placed in the
// sheet by configuration) shows the contact's normal force spread as a Gaussian around where
// the contact lies on the pad, plus noise:
//     p_ij = gain · f_n · w_ij / Σw,   w_ij = exp(−‖a_ij − c‖² / (2σ²)),
// with a_ij the sensel's array position (tactile_centroid.hpp's coordinates) and c the array
// position of the fingertip-cloud node nearest the contact point (the inverse of the seed's
// eq. 6.1 mapping, tabulated at construction). Values are rounded and clamped to 0 … 255.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "planner_online/fingertip_mapping.hpp"
#include "planner_online/tactile_centroid.hpp"
#include "wire/tactile_protocol.hpp"

namespace graspd::mocks {

struct TactileSimulationSettings {
  int rows = 8;                     // the sheet
  int cols = 20;
  std::vector<wire::tactile::FingertipRegion> regions;  // one per finger
  double counts_per_newton = 25.0;  // gain: 10 N on one sensel would saturate (255)
  double spread = 0.003;            // σ, m: about one sensel pitch
  double noise = 1.0;               // standard deviation of additive noise, counts
  std::uint32_t seed = 1;
};

class TactileSimulation {
 public:
  TactileSimulation(const online::FingertipCloud& cloud, TactileSimulationSettings settings,
                    online::TactileGeometry geometry = {});

  // Array position of the contact for a point given in the fingertip frame.
  Eigen::Vector2d arrayPosition(const Eigen::Vector3d& point_in_fingertip) const;
  // Clears the sheet to noise, then adds each touching fingertip's pressure.
  void beginFrame();
  void addContact(int finger, const Eigen::Vector3d& point_in_fingertip, double normal_force);
  // Adds the noise, rounds and clamps into sensels().
  void endFrame();
  const std::vector<std::uint8_t>& sensels() const { return sensels_; }
  const TactileSimulationSettings& settings() const { return settings_; }

 private:
  online::FingertipMap map_;
  TactileSimulationSettings settings_;
  online::TactileGeometry geometry_;
  std::vector<Eigen::Vector2d> node_array_;  // array position of every cloud node
  std::vector<double> pressure_;
  std::vector<std::uint8_t> sensels_;
  std::mt19937 rng_;
};

}  // namespace graspd::mocks
