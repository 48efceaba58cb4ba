// Grasp matrices: partial, complete and selected.
#include "planner_online/grasp_matrix.hpp"

namespace graspd::online {

Matrix6 wrenchTransfer(const Vector3& position, const Vector3& center) {
  Matrix6 p = Matrix6::Identity();
  p.block<3, 3>(3, 0) = crossMatrix(position - center);
  return p;
}

Matrix6 partialGraspMatrix(const Contact& contact, const Vector3& center) {
  const Matrix3 r = ContactFrame::fromNormal(contact.normal).rotation();
  Matrix6 rbar = Matrix6::Zero();
  rbar.block<3, 3>(0, 0) = r;
  rbar.block<3, 3>(3, 3) = r;
  return wrenchTransfer(contact.position, center) * rbar;
}

Eigen::MatrixXd completeGraspMatrix(const std::vector<Contact>& contacts, const Vector3& center) {
  Eigen::MatrixXd g(6, 6 * contacts.size());
  for (std::size_t i = 0; i < contacts.size(); ++i)
    g.block<6, 6>(0, 6 * i) = partialGraspMatrix(contacts[i], center);
  return g;
}

Eigen::MatrixXd selectionMatrix(ContactModel model, int contact_count) {
  const int li = transmittedComponents(model);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(li * contact_count, 6 * contact_count);
  for (int i = 0; i < contact_count; ++i) {
    for (int k = 0; k < std::min(li, 3); ++k) h(li * i + k, 6 * i + k) = 1.0;
    if (model == ContactModel::SoftFinger) h(li * i + 3, 6 * i + 3) = 1.0;  // moment about n̂
  }
  return h;
}

Eigen::MatrixXd graspMatrix(const std::vector<Contact>& contacts, const Vector3& center,
                            ContactModel model) {
  return completeGraspMatrix(contacts, center) *
         selectionMatrix(model, static_cast<int>(contacts.size())).transpose();
}

Eigen::MatrixXd scaleTorqueRows(const Eigen::MatrixXd& g, double torque_scale) {
  Eigen::MatrixXd scaled = g;
  scaled.bottomRows(3) /= torque_scale;
  return scaled;
}

}  // namespace graspd::online
