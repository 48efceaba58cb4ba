// The planner's answer placed in the world; see planned_grasp.hpp.
#include "config/planned_grasp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "planner/posture_problem.hpp"

namespace graspd::config {

using namespace graspd::planner;

namespace {

// The pad's normal carried from the fingertip frame to {W} (two points of the frame, so the
// rotation alone), against the inward contact normal.
std::vector<double> padTilts(const HandModel& hand, const HandPosture& posture, const Matrix3X& normals,
                             const Eigen::Isometry3d& object) {
  std::vector<double> tilt;
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const FingerModel& finger = hand.fingers[static_cast<std::size_t>(f)];
    if (finger.pad_normal.isZero()) {
      tilt.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const int last = static_cast<int>(finger.rows.size()) - 1;
    const Vector3 pad = object.linear() * (posture.linkPoint(f, last, finger.tip + finger.pad_normal) -
                                           posture.linkPoint(f, last, finger.tip));
    tilt.push_back(std::acos(std::clamp(pad.normalized().dot(normals.col(f)), -1.0, 1.0)));
  }
  return tilt;
}

}  // namespace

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
  const Matrix3X contacts = evaluation.contactPoints(v);
  HandPosture& posture = evaluation.posture();
  Eigen::Isometry3d hand_in_object = Eigen::Isometry3d::Identity();
  hand_in_object.linear() = posture.rotation();
  hand_in_object.translation() = posture.translation();
  const Eigen::Isometry3d& object = request.object.pose;
  plan.wrist_in_world = object * hand_in_object;
  plan.contact_radius = evaluation.contactRadius();
  plan.contacts = (object * contacts).eval();
  plan.normals.resize(3, contacts.cols());
  for (int f = 0; f < contacts.cols(); ++f)  // the sphere's normal, also on an edge (fingertip_contact.hpp)
    plan.normals.col(f) = -(object.linear() *
                            fingertipContact(posture, *request.object.model, f, plan.contact_radius, false).normal);
  plan.pad_tilt = padTilts(request.hand.model, posture, plan.normals, object);
  for (const auto& points : evaluation.deviatedContactsAt(contacts)) {
    Matrix3X world(3, static_cast<Eigen::Index>(points.size()));
    for (std::size_t s = 0; s < points.size(); ++s)
      world.col(static_cast<Eigen::Index>(s)) = object * points[s].position;
    plan.deviated.push_back(world);
  }
  return plan;
}

}  // namespace graspd::config
