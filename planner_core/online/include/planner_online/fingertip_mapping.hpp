// FingertipMap: from a tactile centroid (2-D array coordinates) to a node of the fingertip's
// surface point cloud (3-D), by the seed's eq. 6.1 / 7.8: the node P minimising
//     Σ_{i=1..4} ( ‖P − p_i^corn‖ − ‖c − a_i‖ )²
// where p_i^corn are the cloud nodes under the four corner sensels and a_i those sensels'
// array positions, i.e. distances are assumed the same on the array and on the fingertip.
//
// The search over every node runs once per table cell at construction; online, nodeFor() is a
// table lookup (constant time, no allocation, no exceptions). Cloud frame: the fingertip's own
// (the last DH frame of FingerKinematics), metres; array coordinates as tactile_centroid.hpp.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "planner_online/finger_kinematics.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::online {

struct FingertipCloud {
  Matrix3X nodes;                                 // 3 × N, fingertip frame, m
  std::array<int, 4> corner_nodes{};              // nodes under sensels (0,0), (3,0), (3,3), (0,3)
  std::array<Eigen::Vector2d, 4> corner_array{};  // the same sensels in array coordinates, m
};

// Throws InvalidInput (field "fingertip_cloud…") for an empty cloud or a corner index out of range.
void validateFingertipCloud(const FingertipCloud& cloud);

// The eq. 6.1 objective minimiser by exhaustive search (the reference for the table).
int nearestNodeByDistances(const FingertipCloud& cloud, const Eigen::Vector2d& centroid);

// The pad's outward unit normal at `tip` (fingertip frame): the least principal axis of the
// cloud's nodes within kPadNormalRadius of the tip, turned away from the centroid of the whole
// (convex) pad. Zero when fewer than 3 nodes lie that close (a tip off the pad). Both worlds'
// contact spheres and the planner's pad-tilt constraint use it.
inline constexpr double kPadNormalRadius = 0.003;  // m: the DLR/HIT II pad's nodes are ~1 mm apart
Vector3 padNormalAt(const FingertipCloud& cloud, const Vector3& tip);

class FingertipMap {
 public:
  // Tabulates the array's corner rectangle with square cells of side `cell` (m).
  explicit FingertipMap(FingertipCloud cloud, double cell = 0.25e-3);

  // Node for a centroid (clamped to the array rectangle).
  int nodeFor(double x, double y) const noexcept;
  const Vector3 nodePosition(int node) const noexcept { return cloud_.nodes.col(node); }
  const FingertipCloud& cloud() const { return cloud_; }
  double cellSize() const { return cell_; }
  // Centre of the table cell containing (x, y), after clamping.
  Eigen::Vector2d cellCentre(double x, double y) const noexcept;

 private:
  FingertipCloud cloud_;
  double cell_;
  Eigen::Vector2d origin_;  // lower corner of the rectangle
  int nx_ = 0, ny_ = 0;
  std::vector<int> table_;  // ny_ × nx_, row-major
};

// The contact point in the hand frame {H}: the node under the centroid (x, y), carried by the
// fingertip frame (the finger's last DH frame) at the finger's last update(). Real-time safe.
Vector3 contactPointInHand(const FingerKinematics& finger, const FingertipMap& map, double x,
                           double y) noexcept;

}  // namespace graspd::online
