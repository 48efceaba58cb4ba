// Hand model bookkeeping and validation; see hand_model.hpp.
#include "planner_online/hand_model.hpp"

#include <algorithm>
#include <cmath>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

int HandModel::jointCount() const {
  return jointOffset(fingerCount());
}

int HandModel::jointOffset(int finger) const {
  int offset = 0;
  for (int f = 0; f < finger; ++f) offset += fingers[f].actuated_count;
  return offset;
}

JointLayout HandModel::jointLayout() const {
  std::vector<int> counts;
  for (const FingerModel& f : fingers) counts.push_back(f.actuated_count);
  return JointLayout(counts, "fingers");
}

int HandModel::fingerIndex(const std::string& name) const {
  const auto it = std::find(finger_names.begin(), finger_names.end(), name);
  return it == finger_names.end() ? -1 : static_cast<int>(it - finger_names.begin());
}

namespace {

// ≥ 3 corners on one plane (within 0.1 mm) turning the same way at every corner.
void validatePalmPlate(const PalmPlate& plate, const std::string& path) {
  const auto& c = plate.corners;
  if (c.size() < 3) throw InvalidInput(path + ".corners", "needs at least 3 corners");
  if (!(plate.half_thickness >= 0.0))
    throw InvalidInput(path + ".half_thickness", "must be ≥ 0 (m)");
  Vector3 normal = Vector3::Zero();
  for (std::size_t k = 1; k + 1 < c.size(); ++k) normal += (c[k] - c[0]).cross(c[k + 1] - c[0]);
  if (!(normal.norm() > 1e-12)) throw InvalidInput(path + ".corners", "span no area");
  normal.normalize();
  for (const Vector3& p : c) {
    if (std::abs((p - c[0]).dot(normal)) > 1e-4)
      throw InvalidInput(path + ".corners", "must lie in one plane (within 0.1 mm)");
  }
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Vector3 turn =
        (c[(k + 1) % c.size()] - c[k]).cross(c[(k + 2) % c.size()] - c[(k + 1) % c.size()]);
    if (turn.dot(normal) < -1e-12)
      throw InvalidInput(path + ".corners", "must go round a convex polygon in order");
  }
}

}  // namespace

void validateHandModel(const HandModel& hand) {
  const int n = hand.fingerCount();
  if (n == 0) throw InvalidInput("fingers", "needs at least one finger");
  if (static_cast<int>(hand.finger_names.size()) != n || static_cast<int>(hand.lower.size()) != n ||
      static_cast<int>(hand.upper.size()) != n ||
      static_cast<int>(hand.link_capsules.size()) != n) {
    throw InvalidInput("fingers", "names, limits and link capsules need one entry per finger");
  }
  for (int f = 0; f < n; ++f) {
    const FingerModel& m = hand.fingers[f];
    const std::string p = "fingers[" + std::to_string(f) + "]";
    if (hand.lower[f].size() != m.actuated_count || hand.upper[f].size() != m.actuated_count)
      throw InvalidInput(p + ".limits", "needs one limit pair per actuated joint");
    for (int k = 0; k < m.actuated_count; ++k) {
      if (!(hand.lower[f][k] < hand.upper[f][k]))
        throw InvalidInput(p + ".limits", "lower limit must be below the upper limit");
    }
    for (const LinkCapsule& c : hand.link_capsules[f]) {
      if (c.row < 0 || c.row >= static_cast<int>(m.rows.size()))
        throw InvalidInput("link_capsules.row", "must index a DH row");
      if (!(c.radius >= 0.0)) throw InvalidInput("link_capsules.radius", "must be ≥ 0 (m)");
    }
  }
  for (std::size_t k = 0; k < hand.palm_plates.size(); ++k)
    validatePalmPlate(hand.palm_plates[k], "palm_plates[" + std::to_string(k) + "]");
  if (!hand.abduction_order.empty()) {
    if (hand.abduction_joint < 0)
      throw InvalidInput("abduction.joint", "is required with abduction.order");
    std::vector<int> seen;
    for (int f : hand.abduction_order) {
      if (f < 0 || f >= n) throw InvalidInput("abduction.order", "names an unknown finger");
      if (hand.abduction_joint >= hand.fingers[f].actuated_count)
        throw InvalidInput("abduction.joint",
                           "must index an actuated joint of every ordered finger");
      if (std::find(seen.begin(), seen.end(), f) != seen.end())
        throw InvalidInput("abduction.order", "lists a finger twice");
      seen.push_back(f);
    }
  }
}

}  // namespace graspd::online
