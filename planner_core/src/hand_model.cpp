// Hand model bookkeeping and validation; see hand_model.hpp.
#include "planner_core/hand_model.hpp"

#include <algorithm>

#include "planner_core/invalid_input.hpp"

namespace graspd::planner {

int HandModel::jointCount() const {
  return jointOffset(fingerCount());
}

int HandModel::jointOffset(int finger) const {
  int offset = 0;
  for (int f = 0; f < finger; ++f) offset += fingers[f].actuated;
  return offset;
}

int HandModel::fingerIndex(const std::string& name) const {
  const auto it = std::find(finger_names.begin(), finger_names.end(), name);
  return it == finger_names.end() ? -1 : static_cast<int>(it - finger_names.begin());
}

void validateHandModel(const HandModel& hand) {
  const int n = hand.fingerCount();
  if (n == 0) throw InvalidInput("fingers", "needs at least one finger");
  if (static_cast<int>(hand.finger_names.size()) != n || static_cast<int>(hand.lower.size()) != n ||
      static_cast<int>(hand.upper.size()) != n || static_cast<int>(hand.link_points.size()) != n) {
    throw InvalidInput("fingers", "names, limits and link points need one entry per finger");
  }
  for (int f = 0; f < n; ++f) {
    const FingerModel& m = hand.fingers[f];
    const std::string p = "fingers[" + std::to_string(f) + "]";
    if (hand.lower[f].size() != m.actuated || hand.upper[f].size() != m.actuated)
      throw InvalidInput(p + ".limits", "needs one limit pair per actuated joint");
    for (int k = 0; k < m.actuated; ++k) {
      if (!(hand.lower[f][k] < hand.upper[f][k]))
        throw InvalidInput(p + ".limits", "lower limit must be below the upper limit");
    }
    for (const LinkSamplePoint& lp : hand.link_points[f]) {
      if (lp.row < 0 || lp.row >= static_cast<int>(m.rows.size()))
        throw InvalidInput("link_points.row", "must index a DH row");
      if (!(lp.clearance >= 0.0)) throw InvalidInput("link_points.clearance", "must be ≥ 0 (m)");
    }
  }
  for (const PalmSamplePoint& pp : hand.palm_points) {
    if (!(pp.clearance >= 0.0)) throw InvalidInput("palm_points.clearance", "must be ≥ 0 (m)");
  }
  if (!hand.abduction_order.empty()) {
    if (hand.abduction_joint < 0)
      throw InvalidInput("abduction.joint", "is required with abduction.order");
    std::vector<int> seen;
    for (int f : hand.abduction_order) {
      if (f < 0 || f >= n) throw InvalidInput("abduction.order", "names an unknown finger");
      if (hand.abduction_joint >= hand.fingers[f].actuated)
        throw InvalidInput("abduction.joint",
                           "must index an actuated joint of every ordered finger");
      if (std::find(seen.begin(), seen.end(), f) != seen.end())
        throw InvalidInput("abduction.order", "lists a finger twice");
      seen.push_back(f);
    }
  }
}

}  // namespace graspd::planner
