// The pre-shape and a collision-free approach line; see approach_planner.hpp.
#include "sequencer/approach_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "planner_online/finger_kinematics.hpp"
#include "sequencer/closing_preshape.hpp"

namespace graspd::sequencer {

namespace {

struct Sphere {
  Eigen::Vector3d centre;  // {H}
  double radius;
};

// The pre-shaped hand as spheres in {H}: every fingertip pad, and each link capsule sampled.
std::vector<Sphere> handSpheres(const online::HandModel& hand, const Eigen::VectorXd& q, double tip_radius) {
  std::vector<Sphere> out;
  for (int f = 0; f < hand.fingerCount(); ++f) {
    online::FingerKinematics chain(hand.fingers[static_cast<std::size_t>(f)]);
    const int n = hand.fingers[static_cast<std::size_t>(f)].actuated_count;
    (void)chain.update(std::span<const double>(q.data() + hand.jointOffset(f), static_cast<std::size_t>(n)));
    out.push_back({chain.tipPosition(), tip_radius});
    if (static_cast<std::size_t>(f) >= hand.link_capsules.size()) continue;
    for (const online::LinkCapsule& c : hand.link_capsules[static_cast<std::size_t>(f)])
      for (int s = 0; s <= 4; ++s) {
        const Eigen::Vector3d local = c.from + (c.to - c.from) * (s / 4.0);
        out.push_back({chain.point(c.row, local), c.radius});
      }
  }
  return out;
}

// The smallest gap (m, negative: overlap) between the pre-shaped hand and the surface (or the
// table) along the line, and where along it (m from the grasp pose).
std::pair<double, double> gapAlong(const std::vector<Sphere>& spheres, const planner::ObjectShape& shape,
                                   const Eigen::Isometry3d& object_in_world, const Eigen::Isometry3d& grasp,
                                   const Eigen::Vector3d& direction, const ApproachSettings& s) {
  const int samples = std::max(2, static_cast<int>(std::ceil(s.distance / s.sample_spacing)) + 1);
  const Eigen::Isometry3d world_to_object = object_in_world.inverse();
  std::pair<double, double> worst{1e9, 0.0};
  for (int k = 0; k < samples; ++k) {
    Eigen::Isometry3d wrist = grasp;
    const double along = s.distance * k / (samples - 1);
    wrist.translation() += direction * along;
    for (const Sphere& sphere : spheres) {
      const Eigen::Vector3d at = wrist * sphere.centre;
      double gap = shape.signedDistance(world_to_object * at) - sphere.radius;
      if (s.table_height) gap = std::min(gap, at.z() - sphere.radius - *s.table_height);
      if (gap < worst.first) worst = {gap, along};
    }
  }
  return worst;
}

}  // namespace

Approach planApproach(const online::HandModel& hand, const planner::ObjectShape& shape,
                      const Eigen::Isometry3d& object_in_world, const Eigen::Isometry3d& grasp,
                      const Eigen::VectorXd& planned, const Eigen::VectorXd& open, const ApproachSettings& s) {
  Approach a;
  ClosingPreshape preshape = closingPreshape(hand, shape, grasp.inverse() * object_in_world, planned, open, s.preshape);
  a.preshape = preshape.posture;
  a.fingers = std::move(preshape.fingers);
  const std::vector<Sphere> spheres = handSpheres(hand, a.preshape, s.fingertip_radius);
  const Eigen::Matrix3d r = object_in_world.linear();
  const Eigen::Vector3d radial = (grasp.translation() - object_in_world.translation()).normalized();
  const std::pair<Eigen::Vector3d, const char*> candidates[] = {
      {radial, "radial"},         {r.col(0), "object +x"},  {-r.col(0), "object -x"},
      {r.col(1), "object +y"},    {-r.col(1), "object -y"}, {r.col(2), "object +z"},
      {-r.col(2), "object -z"},   {Eigen::Vector3d::UnitZ(), "world up"}};
  std::string gaps;
  double reach = 0.0;
  for (const Sphere& sphere : spheres) reach = std::max(reach, sphere.centre.norm() + sphere.radius);
  a.safe_height = object_in_world.translation().z() + shape.boundingRadius() + reach + s.clearance;
  for (const auto& [direction, name] : candidates) {
    auto [gap, along] = gapAlong(spheres, shape, object_in_world, grasp, direction, s);
    Eigen::Isometry3d pregrasp = grasp;
    pregrasp.translation() += direction * s.distance;
    // …and the way down from the safe height to the pre-grasp pose.
    ApproachSettings down = s;
    down.distance = std::max(0.0, a.safe_height - pregrasp.translation().z());
    const auto [gap_down, along_down] = gapAlong(spheres, shape, object_in_world, pregrasp, Eigen::Vector3d::UnitZ(), down);
    if (gap_down < gap) {
      gap = gap_down;
      along = s.distance + along_down;
    }
    if (gap < s.clearance) {
      char text[96];
      std::snprintf(text, sizeof text, "%s%s %.1f mm at %.0f mm", gaps.empty() ? "" : ", ", name, gap * 1e3, along * 1e3);
      gaps += text;
      continue;
    }
    a.found = true;
    a.direction = direction;
    a.pregrasp = pregrasp;
    a.above = pregrasp;
    a.above.translation().z() = std::max(pregrasp.translation().z(), a.safe_height);
    a.description = name;
    return a;
  }
  char head[160];
  std::snprintf(head, sizeof head, "no straight approach of %.0f mm keeps the pre-shaped hand %.1f mm off the object%s (closest: ",
                s.distance * 1e3, s.clearance * 1e3, s.table_height ? " and the table" : "");
  a.description = head + gaps + ")";
  return a;
}

}  // namespace graspd::sequencer
