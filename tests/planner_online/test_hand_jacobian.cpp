// Hand Jacobian against the finite-difference motion of a finger's contact point.
#include <catch2/catch.hpp>

#include <cmath>

#include "planner_online/grasp_matrix.hpp"
#include "planner_online/hand_jacobian.hpp"

using namespace graspd::online;

namespace {
// A planar three-link finger in the x–y plane rotating about z, links 0.05, 0.04, 0.03 m,
// with the fingertip as the contact point, based at `base`.
struct PlanarFinger {
  Vector3 base = Vector3(0.01, -0.02, 0.0);
  double lengths[3] = {0.05, 0.04, 0.03};
  Vector3 jointOrigin(const Eigen::Vector3d& q, int k) const {
    Vector3 p = base;
    double angle = 0.0;
    for (int i = 0; i < k; ++i) {
      angle += q[i];
      p += lengths[i] * Vector3(std::cos(angle), std::sin(angle), 0.0);
    }
    return p;
  }
  Vector3 tip(const Eigen::Vector3d& q) const { return jointOrigin(q, 3); }
};
}  // namespace

TEST_CASE("hand Jacobian of a revolute chain matches finite differences of the fingertip") {
  const PlanarFinger finger;
  const Eigen::Vector3d q(0.3, -0.5, 0.8);
  HandJoints hand;
  for (int k = 0; k < 3; ++k)
    hand.joints.push_back({JointType::Revolute, Vector3::UnitZ(), finger.jointOrigin(q, k)});
  hand.chain_of_contact = {{0, 1, 2}};
  const Contact contact{finger.tip(q), Vector3(-1, 0.2, 0.1).normalized()};
  const Eigen::MatrixXd z = contactTwistMap(contact, hand, 0);
  const double h = 1e-7;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const Vector3 fd = (finger.tip(qp) - finger.tip(qm)) / (2 * h);
    REQUIRE((z.col(k).head<3>() - fd).norm() < 1e-8);
    REQUIRE((z.col(k).tail<3>() - Vector3::UnitZ()).norm() == 0.0);
  }
  // J = H R̄ᵀ Z: the hard-finger rows are the fingertip velocity in the contact frame.
  const Eigen::MatrixXd j = handJacobian({contact}, hand, ContactModel::HardFinger);
  REQUIRE(j.rows() == 3);
  const Matrix3 r = ContactFrame::fromNormal(contact.normal).rotation();
  REQUIRE((j - r.transpose() * z.topRows(3)).norm() < 1e-15);
}

TEST_CASE("prismatic joints and joints off the chain") {
  HandJoints hand;
  hand.joints = {{JointType::Prismatic, Vector3::UnitY(), Vector3::Zero()},
                 {JointType::Revolute, Vector3::UnitX(), Vector3(0, 0, 0.1)}};
  hand.chain_of_contact = {{0}, {1}};
  const std::vector<Contact> contacts = {{Vector3(0, 0, 0.05), Vector3(0, 0, -1)},
                                         {Vector3(0, 0.02, 0.1), Vector3(0, -1, 0)}};
  const Eigen::MatrixXd jc = completeHandJacobian(contacts, hand);
  REQUIRE(jc.rows() == 12);
  // Contact 0 only moves with joint 0, along y, with no rotation.
  const Matrix3 r0 = ContactFrame::fromNormal(contacts[0].normal).rotation();
  REQUIRE((jc.block(0, 0, 3, 1) - r0.transpose() * Vector3::UnitY()).norm() < 1e-15);
  REQUIRE(jc.block(3, 0, 3, 1).norm() == 0.0);
  REQUIRE(jc.block(0, 1, 6, 1).norm() == 0.0);
  // Contact 1 rotates about x through (0, 0, 0.1): velocity x̂ × (0, 0.02, 0) = (0, 0, 0.02).
  const Matrix3 r1 = ContactFrame::fromNormal(contacts[1].normal).rotation();
  REQUIRE((jc.block(6, 1, 3, 1) - r1.transpose() * Vector3(0, 0, 0.02)).norm() < 1e-15);
  REQUIRE(jc.block(6, 0, 6, 1).norm() == 0.0);
}
