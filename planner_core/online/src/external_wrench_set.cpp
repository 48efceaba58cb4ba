// External wrench sets from task states and centre-of-mass uncertainty.
#include "planner_online/external_wrench_set.hpp"

namespace graspd::online {

std::vector<Vector3> centerOfMassSamples(double half_width, int samples_per_axis) {
  return centerOfMassSamples(Vector3::Constant(half_width), samples_per_axis);
}

std::vector<Vector3> centerOfMassSamples(const Vector3& half_widths, int samples_per_axis) {
  std::vector<Vector3> out;
  const int n = std::max(samples_per_axis, 1);
  auto coordinate = [&](int axis, int k) {
    return n == 1 ? 0.0 : -half_widths[axis] + 2.0 * half_widths[axis] * k / (n - 1);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) out.emplace_back(coordinate(0, i), coordinate(1, j), coordinate(2, k));
  return out;
}

Matrix6X weightWrenches(double mass, const std::vector<Vector3>& gravity_per_state,
                        const std::vector<Vector3>& center_offsets) {
  Matrix6X w(6, gravity_per_state.size() * center_offsets.size());
  int col = 0;
  for (const Vector3& g : gravity_per_state) {
    const Vector3 force = mass * g;
    for (const Vector3& s : center_offsets) {
      w.col(col).head<3>() = force;
      w.col(col).tail<3>() = s.cross(force);
      ++col;
    }
  }
  return w;
}

}  // namespace graspd::online
