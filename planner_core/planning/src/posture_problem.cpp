// Objectives and constraints of the posture optimisation; see posture_problem.hpp.
#include "planner/posture_problem.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "planner/deviated_quality.hpp"
#include "planner/fingertip_contact.hpp"
#include "planner/solid_clearance.hpp"
#include "planner/surface_contact_wrenches.hpp"
#include "planner_online/friction_cone.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::planner {

std::string_view toString(ConstraintFamily family) {
  switch (family) {
    case ConstraintFamily::JointLimits:
      return "joint_limits";
    case ConstraintFamily::FingertipOnSurface:
      return "fingertip_on_surface";
    case ConstraintFamily::AbductionOrder:
      return "abduction_order";
    case ConstraintFamily::NoPenetration:
      return "no_penetration";
    case ConstraintFamily::ForceClosure:
      return "force_closure";
    case ConstraintFamily::DeviatedContacts:
      return "deviated_contacts";
    case ConstraintFamily::JointTorques:
      return "joint_torques";
  }
  return "unknown";
}

PostureProblem::PostureProblem(HandPosture posture, const ObjectShape& shape,
                               PostureProblemSettings settings)
    : posture_(std::move(posture)),
      shape_(shape),
      settings_(std::move(settings)),
      solver_(settings_.q) {
  if (!settings_.wrench.torque_scale)
    throw InvalidInput("torque_scale", "must be set for the planner");
  if (settings_.deviated_points < 1) throw InvalidInput("deviated_points", "must be ≥ 1");
  if (!(settings_.compatibility_damping >= 0.0))
    throw InvalidInput("compatibility_damping", "must be ≥ 0 (m/rad)");
  if (!(settings_.deviation_radius >= 0.0))
    throw InvalidInput("deviation_radius", "must be ≥ 0 (m)");
  solver_.setBasisGradientAtKinks(true);
}

void PostureProblem::bounds(double wrist_reach, Eigen::VectorXd& lower,
                            Eigen::VectorXd& upper) const {
  const HandModel& hand = posture_.hand();
  lower.resize(variableCount());
  upper.resize(variableCount());
  for (int f = 0; f < hand.fingerCount(); ++f) {
    lower.segment(hand.jointOffset(f), hand.fingers[f].actuated_count) = hand.lower[f];
    upper.segment(hand.jointOffset(f), hand.fingers[f].actuated_count) = hand.upper[f];
  }
  const int w = posture_.wristIndex();
  lower.segment<3>(w).setConstant(-wrist_reach);
  upper.segment<3>(w).setConstant(wrist_reach);
  lower.segment<3>(w + 3).setConstant(-2 * std::numbers::pi);
  upper.segment<3>(w + 3).setConstant(2 * std::numbers::pi);
}

double PostureProblem::contactRadius() const {
  return settings_.pad_tilt ? settings_.pad_tilt->contact_radius : 0.0;
}

FingertipContact PostureProblem::contactOf(int finger, bool jacobians) const {
  return fingertipContact(posture_, shape_, finger, contactRadius(), jacobians);
}

Matrix3X PostureProblem::contactPoints(const Eigen::VectorXd& v) {
  posture_.update(v);
  Matrix3X t(3, fingerCount());
  for (int f = 0; f < fingerCount(); ++f) t.col(f) = contactOf(f, false).point;
  return t;
}

double PostureProblem::qDistance(const Eigen::VectorXd& v, Eigen::VectorXd* gradient) {
  const SurfaceContactWrenches sw = surfaceContactWrenches(shape_, contactPoints(v), settings_.wrench);
  const QDistanceResult r =
      solver_.distance(sw.wrenches.wrenches, Vector6::Zero(), gradient != nullptr);
  if (gradient) {
    gradient->setZero(variableCount());
    if (r.wrench_gradient.cols() > 0) {
      const Matrix3X g = contactPositionGradient(sw, r.wrench_gradient);
      for (int f = 0; f < fingerCount(); ++f)
        *gradient += contactOf(f, true).point_jacobian.transpose() * g.col(f);
    }
  }
  // An LP that fails (it should not: co(W) is bounded) reads as "far from force closure".
  return r.solved ? r.value : 1.0;
}

double PostureProblem::compatibilityAt(const Eigen::VectorXd& v) {
  posture_.update(v);
  double c = 0.0;
  const auto& weights = settings_.finger_weights;
  for (int f = 0; f < fingerCount(); ++f) {
    const FingertipContact contact = contactOf(f, false);
    const Eigen::Matrix3Xd j = contactFingerJacobian(posture_, contact, f);
    const double lambda = settings_.compatibility_damping;
    const Matrix3 m = j * j.transpose() + lambda * lambda * Matrix3::Identity();
    const FrictionCone cone(ContactFrame::fromNormal(-contact.normal),
                            settings_.wrench.friction, settings_.wrench.cone_edges,
                            EdgeNormalization::UnitLength);
    double ci = 0.0;
    for (int k = 0; k < cone.edgeCount(); ++k) {
      const Vector3 u = cone.edges().col(k);
      ci += 1.0 / (u.dot(m * u));
    }
    c += (weights.empty() ? 1.0 : weights[f]) * ci;
  }
  return c;
}

double PostureProblem::compatibility(const Eigen::VectorXd& v, Eigen::VectorXd* gradient) {
  if (gradient) {
    constexpr double kStep = 1e-6;
    gradient->resize(variableCount());
    Eigen::VectorXd x = v;
    for (int k = 0; k < variableCount(); ++k) {
      x[k] = v[k] + kStep;
      const double up = compatibilityAt(x);
      x[k] = v[k] - kStep;
      const double down = compatibilityAt(x);
      x[k] = v[k];
      (*gradient)[k] = (up - down) / (2 * kStep);
    }
  }
  return compatibilityAt(v);
}

std::vector<std::vector<Contact>> PostureProblem::deviatedContactsAt(const Matrix3X& t) const {
  std::vector<std::vector<Contact>> out;
  for (int f = 0; f < t.cols(); ++f)
    out.push_back(
        deviatedContacts(shape_, t.col(f), settings_.deviation_radius, settings_.deviated_points));
  return out;
}

void PostureProblem::useJobPool(JobPool* pool) {
  pool_ = pool;
  difference_hulls_.resize(pool ? pool->threads() : 1);
}

Eigen::VectorXd PostureProblem::marginTermsAt(const Matrix3X& t, SimplicialHull& hull) const {
  const int terms = marginTermCount();
  std::vector<Contact> contacts;
  for (int f = 0; f < t.cols(); ++f)
    contacts.push_back({t.col(f), -shape_.outwardNormal(t.col(f))});
  const PrimitiveWrenches w = buildPrimitiveWrenches(contacts, settings_.wrench);
  // Too few wrenches to span 6-D: as far from holding as the planner measures.
  if (!hull.compute(w.wrenches)) return Eigen::VectorXd::Constant(terms, -1.0);
  const std::vector<FacetPlane> facets = facetPlanes(hull);
  const auto deviated = deviatedContactsAt(t);
  Eigen::MatrixXd m = settings_.task
                          ? taskMarginTerms(w, facets, deviated, settings_.wrench, *settings_.task)
                          : deviatedQualityTerms(w, facets, deviated, settings_.wrench);
  m.transposeInPlace();  // term index i·S + s
  return Eigen::Map<const Eigen::VectorXd>(m.data(), terms);
}

Eigen::VectorXd PostureProblem::marginTerms(const Eigen::VectorXd& v, Eigen::MatrixXd* jacobian) {
  const Matrix3X t = contactPoints(v);
  const Eigen::VectorXd value = marginTermsAt(t, hull_);
  if (!jacobian) return value;
  // Forward differences along each contact's tangent plane: the fingertips are held on the
  // surface by the equality constraints, so the normal derivative is left out (zero). Each
  // difference is a hull of its own, independent of the others: they run as jobs on the pool
  // (one hull workspace per worker) and are summed in contact order afterwards, so the result
  // does not depend on the thread count.
  constexpr double kStep = 1e-6;
  const int terms = marginTermCount(), contacts = static_cast<int>(t.cols());
  std::vector<Vector3> directions(2 * contacts);
  for (int f = 0; f < contacts; ++f) {
    const ContactFrame frame = ContactFrame::fromNormal(shape_.outwardNormal(t.col(f)));
    directions[2 * f] = frame.tangent;
    directions[2 * f + 1] = frame.bitangent;
  }
  std::vector<Eigen::VectorXd> slopes(2 * contacts);
  auto difference = [&](int k, int worker) {
    Matrix3X moved = t;
    moved.col(k / 2) += kStep * directions[k];
    slopes[k] = (marginTermsAt(moved, difference_hulls_[worker]) - value) / kStep;
  };
  if (pool_) {
    pool_->run(2 * contacts, difference);
  } else {
    for (int k = 0; k < 2 * contacts; ++k) difference(k, 0);
  }
  posture_.update(v);
  jacobian->setZero(terms, variableCount());
  for (int f = 0; f < contacts; ++f) {
    const PointJacobian moves = contactOf(f, true).point_jacobian;
    for (int k = 2 * f; k < 2 * f + 2; ++k) *jacobian += slopes[k] * directions[k].transpose() * moves;
  }
  return value;
}

double PostureProblem::deviatedMargin(const Eigen::VectorXd& v, Eigen::VectorXd* gradient) {
  Eigen::MatrixXd jac;
  const Eigen::VectorXd terms = marginTerms(v, gradient ? &jac : nullptr);
  Eigen::Index worst = 0;
  const double value = terms.minCoeff(&worst);
  if (gradient) *gradient = jac.row(worst).transpose();
  return value;
}

int PostureProblem::abductionCount() const {
  const auto& order = posture_.hand().abduction_order;
  return order.empty() ? 0 : static_cast<int>(order.size()) - 1;
}

namespace {

int solidCount(const HandModel& hand) {
  int n = static_cast<int>(hand.palm_plates.size());
  for (const auto& capsules : hand.link_capsules) n += static_cast<int>(capsules.size());
  return n;
}

}  // namespace

int PostureProblem::penetrationCount() const {
  const HandModel& hand = posture_.hand();
  const int solids = settings_.support ? 2 * solidCount(hand) + hand.fingerCount() : solidCount(hand);
  return solids + (settings_.pad_tilt ? hand.fingerCount() : 0);
}

std::string PostureProblem::solidName(int row) const {
  const HandModel& hand = posture_.hand();
  const int solids = solidCount(hand);
  const int pads = penetrationCount() - (settings_.pad_tilt ? hand.fingerCount() : 0);
  if (row >= pads) {
    std::ostringstream name;
    const long degrees = std::lround(settings_.pad_tilt->max_tilt * 180.0 / std::numbers::pi);
    const std::string& finger = hand.finger_names[static_cast<std::size_t>(row - pads)];
    if (settings_.pad_tilt->contact_radius > 0.0)
      name << finger << " pad (its contact sphere touches more than " << degrees << "° off the pad's centre)";
    else
      name << finger << " pad's probe (" << settings_.pad_tilt->probe_depth * 1e3
           << " mm behind the pad: the pad tilted more than " << degrees << "° off its contact normal)";
    return name.str();
  }
  if (row >= 2 * solids) return hand.finger_names[static_cast<std::size_t>(row - 2 * solids)] + " fingertip below the table";
  if (row >= solids) return solidName(row - solids) + " below the table";
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const int n = static_cast<int>(hand.link_capsules[f].size());
    if (row < n)
      return hand.finger_names[f] + " link capsule " + std::to_string(row) + " (DH row " +
             std::to_string(hand.link_capsules[f][row].row) + ")";
    row -= n;
  }
  return "palm plate " + std::to_string(row);
}

void PostureProblem::surfaceResiduals(const Eigen::VectorXd& v, Eigen::VectorXd& r,
                                      Eigen::MatrixXd* jac) {
  posture_.update(v);
  r.resize(fingerCount());
  if (jac) jac->resize(fingerCount(), variableCount());
  for (int f = 0; f < fingerCount(); ++f) {  // sd(c) − r: the contact sphere on the surface
    const FingertipContact c = contactOf(f, jac != nullptr);
    r[f] = shape_.signedDistance(c.centre) - c.radius;
    if (jac) jac->row(f) = signedDistanceGradient(shape_, c.centre).transpose() * c.centre_jacobian;
  }
}

void PostureProblem::abductionResiduals(const Eigen::VectorXd& v, Eigen::VectorXd& r,
                                        Eigen::MatrixXd* jac) {
  const HandModel& hand = posture_.hand();
  const int n = abductionCount();
  r.resize(n);
  if (jac) jac->setZero(n, variableCount());
  for (int j = 0; j < n; ++j) {
    const int a = hand.jointOffset(hand.abduction_order[j]) + hand.abduction_joint;
    const int b = hand.jointOffset(hand.abduction_order[j + 1]) + hand.abduction_joint;
    r[j] = v[a] - v[b];
    if (jac) {
      (*jac)(j, a) = 1.0;
      (*jac)(j, b) = -1.0;
    }
  }
}

void PostureProblem::penetrationResiduals(const Eigen::VectorXd& v, Eigen::VectorXd& r,
                                          Eigen::MatrixXd* jac) {
  posture_.update(v);
  const HandModel& hand = posture_.hand();
  r.resize(penetrationCount());
  if (jac) jac->resize(penetrationCount(), variableCount());
  int row = 0;
  // radius (+ solid_clearance) − sd(x*) ≤ 0, with ∂/∂v = −∇sd(x*)ᵀ ∂x*/∂v (x* held fixed in the solid).
  auto add = [&](const DeepestPoint& deepest, double radius, auto&& point_jacobian) {
    r[row] = radius - deepest.signed_distance;
    if (jac)
      jac->row(row) = -signedDistanceGradient(shape_, deepest.point).transpose() * point_jacobian();
    ++row;
  };
  for (int f = 0; f < hand.fingerCount(); ++f) {
    for (const LinkCapsule& c : hand.link_capsules[f]) {
      const DeepestPoint d = deepestPointOnSegment(shape_, posture_.linkPoint(f, c.row, c.from),
                                                   posture_.linkPoint(f, c.row, c.to));
      const Vector3 local = c.from + d.along * (c.to - c.from);
      add(d, c.radius + settings_.solid_clearance, [&] { return posture_.linkPointJacobian(f, c.row, local); });
    }
  }
  std::vector<Vector3> corners;
  for (const PalmPlate& plate : hand.palm_plates) {
    corners.clear();
    for (const Vector3& c : plate.corners) corners.push_back(posture_.handPoint(c));
    const DeepestPoint d = deepestPointOnPolygon(shape_, corners);
    add(d, plate.half_thickness + settings_.solid_clearance,
        [&] { return posture_.handPointJacobian(posture_.toHand(d.point)); });
  }
  if (settings_.support) supportResiduals(*settings_.support, r, jac, row);
  if (settings_.pad_tilt) padTiltResiduals(*settings_.pad_tilt, r, jac, penetrationCount() - hand.fingerCount());
}

void PostureProblem::padTiltResiduals(const PadTilt& pad, Eigen::VectorXd& r, Eigen::MatrixXd* jac, int row) {
  const HandModel& hand = posture_.hand();
  for (int f = 0; f < hand.fingerCount(); ++f, ++row) {
    const FingerModel& finger = hand.fingers[static_cast<std::size_t>(f)];
    if (finger.pad_normal.isZero()) {  // nothing known of the pad: the row never binds
      r[row] = -pad.probe_depth;
      if (jac) jac->row(row).setZero();
      continue;
    }
    if (pad.contact_radius > 0.0) {
      rollingPadTiltRow(pad, f, r, jac, row);
      continue;
    }
    // depth·cos θ − sd(x) ≤ 0 at x fixed in the fingertip frame, ∂/∂v = −∇sd(x)ᵀ ∂x/∂v.
    const int last = static_cast<int>(finger.rows.size()) - 1;
    const Vector3 local = finger.tip - pad.probe_depth * finger.pad_normal;
    const Vector3 x = posture_.linkPoint(f, last, local);
    r[row] = pad.probe_depth * std::cos(pad.max_tilt) - shape_.signedDistance(x);
    if (jac) jac->row(row) = -signedDistanceGradient(shape_, x).transpose() * posture_.linkPointJacobian(f, last, local);
  }
}

void PostureProblem::rollingPadTiltRow(const PadTilt& pad, int f, Eigen::VectorXd& r, Eigen::MatrixXd* jac, int row) {
  // The sphere touches at −r·n(c) from its centre and the pad's centre is at +r·n_pad = tip − c:
  // cos θ = −n_pad·n(c), so r·cos θ_max − r·cos θ = r·cos θ_max + (tip − c)·n(c) ≤ 0, with
  // ∂/∂v = n(c)ᵀ(∂tip/∂v − ∂c/∂v) + (tip − c)ᵀ ∂n/∂c ∂c/∂v (the normal turns as c moves).
  const FingertipContact c = contactOf(f, jac != nullptr);
  const Vector3 arm = c.tip - c.centre;
  r[row] = c.radius * std::cos(pad.max_tilt) + arm.dot(c.normal);
  if (jac)
    jac->row(row) = c.normal.transpose() * (c.tip_jacobian - c.centre_jacobian) +
                    arm.transpose() * sphereNormalJacobian(shape_, c.centre) * c.centre_jacobian;
}

void PostureProblem::supportResiduals(const SupportPlane& plane, Eigen::VectorXd& r, Eigen::MatrixXd* jac, int row) {
  const HandModel& hand = posture_.hand();
  // offset + clearance + radius − n·x at the solid's lowest point (its lowest end or corner:
  // n·x is linear), with ∂/∂v = −nᵀ ∂x/∂v there.
  const auto add = [&](double radius, const Vector3& lowest, auto&& point_jacobian) {
    r[row] = plane.offset + plane.clearance + radius - plane.normal.dot(lowest);
    if (jac) jac->row(row) = -plane.normal.transpose() * point_jacobian();
    ++row;
  };
  for (int f = 0; f < hand.fingerCount(); ++f)
    for (const LinkCapsule& c : hand.link_capsules[f]) {
      const Vector3 a = posture_.linkPoint(f, c.row, c.from), b = posture_.linkPoint(f, c.row, c.to);
      const bool from_lower = plane.normal.dot(a) <= plane.normal.dot(b);
      add(c.radius, from_lower ? a : b, [&] { return posture_.linkPointJacobian(f, c.row, from_lower ? c.from : c.to); });
    }
  for (const PalmPlate& plate : hand.palm_plates) {
    const Vector3* lowest = &plate.corners.front();
    for (const Vector3& c : plate.corners)
      if (plane.normal.dot(posture_.handPoint(c)) < plane.normal.dot(posture_.handPoint(*lowest))) lowest = &c;
    add(plate.half_thickness, posture_.handPoint(*lowest), [&] { return posture_.handPointJacobian(*lowest); });
  }
  for (int f = 0; f < hand.fingerCount(); ++f) {  // the sphere's lowest point: its centre, less r (the tip for r = 0)
    const FingertipContact c = contactOf(f, jac != nullptr);
    add(c.radius, c.centre, [&] { return c.centre_jacobian; });
  }
}

ConstraintReport PostureProblem::report(const Eigen::VectorXd& v, const Eigen::VectorXd& lower,
                                        const Eigen::VectorXd& upper, double tolerance) {
  ConstraintReport rep;
  Eigen::VectorXd r;
  surfaceResiduals(v, r, nullptr);
  rep.surface = r.cwiseAbs().maxCoeff();
  abductionResiduals(v, r, nullptr);
  if (r.size() > 0) {
    rep.abduction = std::max(0.0, r.maxCoeff());
    if (r.maxCoeff() > -tolerance) rep.active.push_back(ConstraintFamily::AbductionOrder);
  }
  penetrationResiduals(v, r, nullptr);
  if (r.size() > 0) {
    Eigen::Index deepest = 0;
    rep.penetration = std::max(0.0, r.maxCoeff(&deepest));
    rep.deepest_solid = solidName(static_cast<int>(deepest));
    if (r.maxCoeff() > -tolerance) rep.active.push_back(ConstraintFamily::NoPenetration);
  }
  const int nq = posture_.jointCount();
  bool at_limit = false;
  for (int k = 0; k < nq; ++k) {
    rep.joint_limits = std::max({rep.joint_limits, lower[k] - v[k], v[k] - upper[k]});
    at_limit = at_limit || v[k] - lower[k] < tolerance || upper[k] - v[k] < tolerance;
  }
  if (at_limit) rep.active.push_back(ConstraintFamily::JointLimits);
  rep.q_distance = qDistance(v, nullptr);
  rep.d_prime = deviatedMargin(v, nullptr);
  return rep;
}

}  // namespace graspd::planner
