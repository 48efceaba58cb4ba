// Primitive wrenches of a grasp (seed §3.1.2): the wrench each friction-cone edge exerts on
// the object, the vertex set W whose convex hull co(W) every quality measure works on.
//
//   w_ij = ( s_ij ; (p_i − c) × s_ij / ρ )
//
// Frames and units: {N}; s_ij dimensionless force directions (see friction_cone.hpp); p_i and
// the reference point c (normally the centre of mass) in m; ρ the torque scale in m, so the
// torque rows are in the same unit as the force rows. Torque is taken as (p − c) × f, the
// moment about c of a force f applied at p (the seed's printed s × p has the opposite sign).
//
// Per contact model: Frictionless gives one wrench along n̂; HardFinger gives n_g; SoftFinger
// gives 2·n_g, each edge paired with a torsional moment ±γ f_n n̂ (γ, m, the torsion
// coefficient: |m_n| ≤ γ f_n), the exact generators of "edge pyramid × torsion interval".
#pragma once

#include <optional>
#include <vector>

#include "planner/online_types.hpp"
#include "planner_online/contact.hpp"
#include "planner_online/friction_cone.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {

struct WrenchSpaceOptions {
  ContactModel model = ContactModel::HardFinger;
  double friction = 0.5;  // μ, dimensionless (ignored by Frictionless)
  int cone_edges = 8;     // n_g
  EdgeNormalization normalization = EdgeNormalization::UnitNormal;
  Vector3 center = Vector3::Zero();  // c, {N}, m: the torque reference point
  std::optional<double> torque_scale;  // ρ, m; default: max_i ‖p_i − c‖ (see defaultTorqueScale)
  double torsion = 0.0;                // γ, m; SoftFinger only, must then be > 0
};

struct PrimitiveWrenches {
  Matrix6X wrenches;                 // 6 × N, column = w_ij
  Matrix3X forces;                   // 3 × N, column = the force direction s_ij in {N}
  std::vector<int> contact_of;       // column → index of its contact
  std::vector<double> normal_force;  // column → n̂_i·s_ij, the normal force the column carries
  double torque_scale = 1.0;         // ρ actually used, m
  Vector3 center = Vector3::Zero();  // c actually used, {N}, m
  int contact_count = 0;

  int size() const { return static_cast<int>(wrenches.cols()); }
};

// Largest distance from `center` to a contact: a characteristic length of the grasp that makes
// the torque rows scale-invariant (Ferrari–Canny's choice). Throws InvalidInput if every
// contact sits on the centre.
double defaultTorqueScale(const std::vector<Contact>& contacts, const Vector3& center);

// Validates the options against the contacts (μ > 0 unless frictionless, n_g ≥ 3, finite
// centre, ρ > 0, γ > 0 for soft fingers, at least one contact; fewer than the model needs to
// force-close is valid: such a grasp is measured, not refused) and throws InvalidInput naming
// the field. `contacts` must already be validated.
void validateWrenchSpaceOptions(const std::vector<Contact>& contacts,
                                const WrenchSpaceOptions& options);

// Builds W. Validates contacts and options first (throws InvalidInput).
PrimitiveWrenches buildPrimitiveWrenches(const std::vector<Contact>& contacts,
                                         const WrenchSpaceOptions& options);

// The primitive wrenches of one contact (columns in the order buildPrimitiveWrenches uses), with
// torque scale ρ and the options' centre; `contact.normal` unit, options valid.
Matrix6X contactWrenches(const Contact& contact, const WrenchSpaceOptions& options,
                         double torque_scale);

// Chain rule from a gradient with respect to the wrenches, dW (6 × N, column j = ∂d/∂w_j), to
// the gradient with respect to the contact positions with normals, ρ and c held fixed:
//   ∂d/∂p_i = Σ_{j of contact i} s_j × (∂d/∂τ_j) / ρ,
// where ∂d/∂τ_j is the torque half of column j. Returns 3 × n_contacts (m⁻¹ times d's unit).
Matrix3X positionGradient(const PrimitiveWrenches& w, const Matrix6X& wrench_gradient);

}  // namespace graspd::planner
