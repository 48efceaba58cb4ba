// Hand Jacobians: per-contact twist maps, complete and selected Jacobians.
#include "planner_online/hand_jacobian.hpp"

#include "planner_online/grasp_matrix.hpp"

namespace graspd::online {

Eigen::MatrixXd contactTwistMap(const Contact& contact, const HandJoints& hand, int contact_index) {
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(6, hand.joints.size());
  for (const int j : hand.chain_of_contact.at(contact_index)) {
    const JointAxis& joint = hand.joints.at(j);
    if (joint.type == JointType::Revolute) {
      z.col(j).head<3>() = joint.axis.cross(contact.position - joint.origin);
      z.col(j).tail<3>() = joint.axis;
    } else {
      z.col(j).head<3>() = joint.axis;
    }
  }
  return z;
}

Eigen::MatrixXd completeHandJacobian(const std::vector<Contact>& contacts, const HandJoints& hand) {
  Eigen::MatrixXd j(6 * contacts.size(), hand.joints.size());
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Matrix3 r = ContactFrame::fromNormal(contacts[i].normal).rotation();
    const Eigen::MatrixXd z = contactTwistMap(contacts[i], hand, static_cast<int>(i));
    j.block(6 * i, 0, 3, z.cols()) = r.transpose() * z.topRows(3);
    j.block(6 * i + 3, 0, 3, z.cols()) = r.transpose() * z.bottomRows(3);
  }
  return j;
}

Eigen::MatrixXd handJacobian(const std::vector<Contact>& contacts, const HandJoints& hand,
                             ContactModel model) {
  return selectionMatrix(model, static_cast<int>(contacts.size())) *
         completeHandJacobian(contacts, hand);
}

}  // namespace graspd::online
