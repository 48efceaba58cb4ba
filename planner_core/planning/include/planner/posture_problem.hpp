// PostureProblem: the objectives and constraints of the two-stage posture optimisation (seed
// §5.2–5.3, §7.1) as functions of the posture vector v of hand_posture.hpp, with gradients.
//
//   stage 1:  min d_Q(0, co(W(v)))                          (Q: default simplex or the task set)
//   stage 2:  min w₁/c(v) + w₂/D′(v)                        (§5.3; w₂ = 0 gives §7.1.2's 1/c)
//             s.t. d_Q(0, co(W(v))) ≤ −m_fc                 (eq. 5.6 / 7.6, with a margin)
//                  D′(v) ≥ m_D   or   task margin ≥ 0       (eq. 5.7 / 7.7)
//   both:     RHC — joint limits (bounds), fingertips on the surface (equalities, eq. 5.3),
//             abduction ordering (eq. 5.4), every link capsule and palm plate outside the
//             object (eq. 5.5, solid_clearance.hpp), when the object rests on a table, above
//             it (SupportPlane), and, when asked, each tactile pad facing its contact (PadTilt,
//             not in the seed: its point fingertips touch with any side) and the fingertip a
//             sphere that rolls on the object (PadTilt::contact_radius, fingertip_contact.hpp);
//   the plan: when asked, the task held at the planned contacts within the joint torque limits
//             (HeldForces, held_forces.hpp: an LP per task state, checked on each posture that
//             meets everything else, not a constraint of the stages).
//
// Gradients: d_Q exactly, from the optimal LP basis through the surface-contact wrenches and
// the posture Jacobians (at kinks the basis's one-sided derivative, see q_distance.hpp); the
// RHC exactly (signed-distance gradients through the point Jacobians); the compatibility
// index by central differences of its closed form (it costs microseconds and is smooth); D′
// and the task margin by forward differences along each contact's tangent plane (they are
// minima over hull facets whose combinatorics change with the contacts; the normal part is
// left to the surface equalities), chained exactly through the fingertip Jacobians.
//
// Frames and units: {O}, m, rad; d_Q, D′ and the task margin in primitive-wrench units; c in
// rad²/m² (Σ of squared force-transmission ratios).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/fingertip_contact.hpp"
#include "planner/held_forces.hpp"
#include "planner/job_pool.hpp"
#include "planner/object_shape.hpp"
#include "planner/online_types.hpp"
#include "planner/primitive_wrenches.hpp"
#include "planner/q_distance.hpp"
#include "planner/q_set.hpp"
#include "planner/simplicial_hull.hpp"
#include "planner_online/hand_posture.hpp"

namespace graspd::planner {

enum class ConstraintFamily {
  JointLimits,
  FingertipOnSurface,
  AbductionOrder,
  NoPenetration,
  ForceClosure,
  DeviatedContacts,  // D′ > 0, or every deviated point keeps the task (§7.1.2)
  JointTorques,      // the task held at the planned contacts within the torque limits (HeldForces)
};
std::string_view toString(ConstraintFamily family);

// The plane the object rests on (a table), in {O}: the hand's solids and fingertips keep
// n·x ≥ offset + clearance (+ each solid's radius). The planner knows the object from its
// model; without this it would wrap fingers under a lying cylinder and through the table.
struct SupportPlane {
  Vector3 normal = Vector3::UnitZ();  // unit, {O}, pointing away from the table (world up)
  double offset = 0.0;                // m: n·x of a point on the table
  double clearance = 0.003;           // m the hand keeps above it
};

// The tactile pad faces its contact: the angle between the pad's outward normal (FingerModel::
// pad_normal) and the object's inward normal at the tip stays ≤ max_tilt. Held as a point
// `probe_depth` behind the pad centroid, inside the fingertip, staying outside the object:
//     depth·cos(max_tilt) − sd(tip − depth·n_pad) ≤ 0,
// which is the tilt bound to O(depth / the surface's radius of curvature) for a tip on the
// surface (sd(tip − d·n) = d·cos(tilt) on a plane), and has the exact point Jacobian of eq. 5.5's
// rows. Without it the seed's point fingertips may touch with the back of the fingertip, where
// no tactile sensel is (the DLR/HIT II's pad covers its front).
struct PadTilt {
  double max_tilt = 1.0471975511965976;  // rad (60°)
  double probe_depth = 0.001;            // m: ≪ the object's curvature radius, ≫ the RHC tolerance
  // m: the fingertip as both worlds model it, a sphere of this radius whose surface passes
  // through the tip with the pad's normal (fingertip_contact.hpp). > 0: that sphere touches the
  // object (sd(c) = r replaces eq. 5.3), the contact, its wrenches and its deviated points are
  // where it meets the surface, the tilt is the angle there (r·cos θ_max + (tip − c)·n(c) ≤ 0,
  // exact on every surface), and with a support plane the sphere keeps the table clearance (a
  // pad facing down reaches 2r below its tip). 0: the seed's tip point.
  double contact_radius = 0.0;
};

struct PostureProblemSettings {
  WrenchSpaceOptions wrench;  // hard finger; center = centre of mass in {O}; torque_scale set
  QSet q = QSet::regularSimplex();
  std::optional<Matrix6X> task;     // §7.1.2 task wrenches (primitive units); D′ otherwise
  double deviation_radius = 0.004;  // m
  int deviated_points = 4;
  std::vector<double> finger_weights;  // w_fi of c, empty: all 1
  // λ, m/rad: c uses [uᵀ(J Jᵀ + λ² I)u]⁻¹. The undamped index grows without bound at
  // kinematic singularities (a finger that cannot move its tip along u "transmits" infinite
  // force along it) and SLSQP finds them; λ bounds each term by 1/λ². 0 gives the seed's index.
  double compatibility_damping = 0.01;
  double weight_compatibility = 1.0;   // w₁
  double weight_d_prime = 0.0;         // w₂ (D′ mode only)
  double force_closure_margin = 1e-3;  // m_fc
  double d_prime_margin = 1e-4;        // m_D
  // m every link capsule and palm plate keeps off the object (eq. 5.5 with a margin; 0: the
  // seed's, a link may touch). A link that touches at the plan meets the object before the pad
  // does on the way in, where no sensel feels it, and leaves the approach no clearance.
  double solid_clearance = 0.0;
  std::optional<SupportPlane> support;  // none: no table (the object held in the air, a fixture)
  std::optional<PadTilt> pad_tilt;      // none: the seed's point fingertips, any side may touch
  std::optional<HeldForces> held_forces;  // none: the seed's plan, in wrench space with F_G alone
};

// Values of every constraint family at a posture (violations ≥ 0, 0 when satisfied).
struct ConstraintReport {
  double surface = 0.0;       // max |signed distance| of a fingertip, m
  double abduction = 0.0;     // max ordering violation, rad
  double penetration = 0.0;   // max depth (radius − signed distance) of a hand solid, m
  std::string deepest_solid;  // which solid that is ("thumb link capsule 0 (DH row 1)", …)
  double joint_limits = 0.0;  // max bound violation, rad
  double q_distance = 0.0;
  double d_prime = 0.0;                  // D′, or the task margin in task mode
  std::vector<ConstraintFamily> active;  // inequalities within tolerance of their bound
};

class PostureProblem {
 public:
  PostureProblem(HandPosture posture, const ObjectShape& shape, PostureProblemSettings settings);

  int variableCount() const { return posture_.variableCount(); }
  int fingerCount() const { return posture_.hand().fingerCount(); }
  const PostureProblemSettings& settings() const { return settings_; }
  const ObjectShape& shape() const { return shape_; }
  HandPosture& posture() { return posture_; }

  // Bounds of v: joint limits; the wrist within `wrist_reach` (m) of the object centre per
  // axis; the rotation vector within ±2π.
  void bounds(double wrist_reach, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;

  double qDistance(const Eigen::VectorXd& v, Eigen::VectorXd* gradient);
  double compatibility(const Eigen::VectorXd& v, Eigen::VectorXd* gradient);
  // D′ of §5.3 (every-wrench rule), or in task mode §7.1.2's worst margin min_k (Λ_k − D_k):
  // the smallest of the margin terms, one per contact and deviated point (term i·S + s), with
  // their Jacobian (terms × |v|).
  double deviatedMargin(const Eigen::VectorXd& v, Eigen::VectorXd* gradient);
  int marginTermCount() const { return fingerCount() * settings_.deviated_points; }
  Eigen::VectorXd marginTerms(const Eigen::VectorXd& v, Eigen::MatrixXd* jacobian);
  // Runs the finite differences of marginTerms as jobs on `pool` (null: on the calling
  // thread). The pool must outlive its use here.
  void useJobPool(JobPool* pool);

  // Residual vectors (rows) with Jacobians (rows × |v|, may be null):
  // fingertip signed distances (= 0), ordering q_j − q_{j+1} (≤ 0), and per hand solid (link
  // capsules finger by finger, then palm plates) radius − min sd over the solid (≤ 0); with a
  // support plane, then per solid again and per fingertip offset + clearance + radius − the
  // lowest n·x of the solid (≤ 0: a capsule's lowest point is an end, a plate's a corner);
  // with a pad tilt, then per finger the PadTilt row (a finger without a pad normal: −depth).
  int surfaceCount() const { return fingerCount(); }
  int abductionCount() const;
  int penetrationCount() const;
  std::string solidName(int penetration_row) const;
  void surfaceResiduals(const Eigen::VectorXd& v, Eigen::VectorXd& r, Eigen::MatrixXd* jac);
  void abductionResiduals(const Eigen::VectorXd& v, Eigen::VectorXd& r, Eigen::MatrixXd* jac);
  void penetrationResiduals(const Eigen::VectorXd& v, Eigen::VectorXd& r, Eigen::MatrixXd* jac);

  ConstraintReport report(const Eigen::VectorXd& v, const Eigen::VectorXd& lower,
                          const Eigen::VectorXd& upper, double tolerance);

  // Contacts at the posture (3 × n_f): where each fingertip touches, the tip point or where its
  // contact sphere meets the surface (fingertip_contact.hpp); what the plan output shows.
  Matrix3X contactPoints(const Eigen::VectorXd& v);
  // m: the contact sphere's radius (PadTilt::contact_radius; 0: the seed's point fingertips).
  double contactRadius() const;
  std::vector<std::vector<Contact>> deviatedContactsAt(const Matrix3X& tips) const;

 private:
  Eigen::VectorXd marginTermsAt(const Matrix3X& tips, SimplicialHull& hull) const;
  void supportResiduals(const SupportPlane& plane, Eigen::VectorXd& r, Eigen::MatrixXd* jac, int row);
  void padTiltResiduals(const PadTilt& pad, Eigen::VectorXd& r, Eigen::MatrixXd* jac, int row);
  void rollingPadTiltRow(const PadTilt& pad, int finger, Eigen::VectorXd& r, Eigen::MatrixXd* jac, int row);
  FingertipContact contactOf(int finger, bool jacobians) const;
  double compatibilityAt(const Eigen::VectorXd& v);

  HandPosture posture_;
  const ObjectShape& shape_;
  PostureProblemSettings settings_;
  QDistanceSolver solver_;
  SimplicialHull hull_;  // reused: its workspace survives between evaluations
  JobPool* pool_ = nullptr;
  std::vector<SimplicialHull> difference_hulls_ = std::vector<SimplicialHull>(1);  // per worker
};

}  // namespace graspd::planner
