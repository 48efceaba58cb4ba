// The planner's answer placed in the world; see planned_grasp.hpp.
#include "config/planned_grasp.hpp"

#include <chrono>

#include "planner/posture_problem.hpp"

namespace graspd::config {

using namespace graspd::planner;

PlannedGrasp planRequest(const PlanRequest& request, const CancelToken& cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  PlannedGrasp plan;
  PlannerSettings settings = request.settings;
  settings.cancel = cancel;
  plan.result = planGrasp(request.hand.model, *request.object.model, settings);
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (plan.result.cancelled) return plan;  // nothing to place: nobody waits for it
  // Re-evaluate the final posture for the world-frame picture.
  PostureProblemSettings problem = request.settings.problem;
  PostureProblem evaluation(HandPosture(request.hand.model), *request.object.model, problem);
  const Eigen::VectorXd& v = plan.result.final().posture;
  const Matrix3X tips = evaluation.tips(v);
  HandPosture& posture = evaluation.posture();
  Eigen::Isometry3d hand_in_object = Eigen::Isometry3d::Identity();
  hand_in_object.linear() = posture.rotation();
  hand_in_object.translation() = posture.translation();
  const Eigen::Isometry3d& object = request.object.pose;
  plan.wrist_in_world = object * hand_in_object;
  plan.contacts = (object * tips).eval();
  plan.normals.resize(3, tips.cols());
  for (int f = 0; f < tips.cols(); ++f)
    plan.normals.col(f) = -(object.linear() * request.object.model->outwardNormal(tips.col(f)));
  for (const auto& points : evaluation.deviatedContactsAt(tips)) {
    Matrix3X world(3, static_cast<Eigen::Index>(points.size()));
    for (std::size_t s = 0; s < points.size(); ++s)
      world.col(static_cast<Eigen::Index>(s)) = object * points[s].position;
    plan.deviated.push_back(world);
  }
  return plan;
}

}  // namespace graspd::config
