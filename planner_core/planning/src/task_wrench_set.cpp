// Task wrench sets in primitive-wrench units; see task_wrench_set.hpp.
#include "planner/task_wrench_set.hpp"

#include <cmath>

#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

TaskWrenchSet taskWrenchSet(const Matrix6X& external, double torque_scale, double grasp_force,
                            double padding) {
  if (!(std::isfinite(grasp_force) && grasp_force > 0.0))
    throw InvalidInput("task.grasp_force", "must be a finite number > 0 (N)");
  if (!(std::isfinite(padding) && padding > 0.0 && padding <= 1.0))
    throw InvalidInput("task.q_padding", "must be in (0, 1]");
  if (!(torque_scale > 0.0)) throw InvalidInput("torque_scale", "must be > 0 (m)");
  if (external.cols() == 0 || !external.allFinite())
    throw InvalidInput("task", "needs at least one finite disturbance");
  TaskWrenchSet out;
  out.grasp_force = grasp_force;
  out.padding = padding;
  out.wrenches = -external / grasp_force;
  out.wrenches.bottomRows<3>() /= torque_scale;
  const double largest = out.wrenches.colwise().norm().maxCoeff();
  if (!(largest > 0.0)) throw InvalidInput("task", "every disturbance is zero");
  const QSet simplex = QSet::regularSimplex(padding * largest);
  Matrix6X vertices(6, out.wrenches.cols() + simplex.size());
  vertices << out.wrenches, simplex.vertices();
  out.q = QSet::fromVertices(vertices, "task");
  return out;
}

}  // namespace graspd::planner
