// The grasp matrix G (seed §2.2–2.3, eqs. 2.2–2.6, 2.14–2.17).
//
//   P_i   = [ I 0 ; S(p_i − c) I ]              (6×6, twist/wrench transfer from c to p_i)
//   R̄_i   = blockdiag(R_i, R_i),  R_i = [n̂ t̂ ô] (contact frame of contact.hpp)
//   G̃_i   = P_i R̄_i                              (partial grasp matrix; seed writes G̃_iᵀ = R̄_iᵀ
//   P_iᵀ) G̃     = [G̃_1 … G̃_nc]                         (complete, 6 × 6n_c) G     = G̃ Hᵀ (selected
//   by the contact model's H, 6 × l)
//
// G maps contact wrench intensities λ (contact-frame components: f_n, f_t, f_o, then moments)
// to the wrench on the object about c in {N}: forces in N, moments in N·m, SI, no torque
// scaling (scale the moment rows yourself where commensurate rows are needed).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "planner_online/contact.hpp"

namespace graspd::online {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// P_i for a contact at `position` about `center`.
Matrix6 wrenchTransfer(const Vector3& position, const Vector3& center);
// G̃_i; `contact.normal` must be unit.
Matrix6 partialGraspMatrix(const Contact& contact, const Vector3& center);
// G̃, 6 × 6n_c.
Eigen::MatrixXd completeGraspMatrix(const std::vector<Contact>& contacts, const Vector3& center);
// H = blockdiag(H_1 … H_nc), l × 6n_c: H_i keeps f_n (frictionless); f_n,f_t,f_o (hard
// finger); and m_n as well (soft finger).
Eigen::MatrixXd selectionMatrix(ContactModel model, int contact_count);
// G = G̃ Hᵀ, 6 × l.
Eigen::MatrixXd graspMatrix(const std::vector<Contact>& contacts, const Vector3& center,
                            ContactModel model);
// Copy of `g` with its moment rows (3–5) divided by `torque_scale` (m), so all rows are in N.
Eigen::MatrixXd scaleTorqueRows(const Eigen::MatrixXd& g, double torque_scale);

}  // namespace graspd::online
