// Grasp matrix: equilibrium meaning, partial/complete/selected forms, classification.
#include <catch2/catch.hpp>

#include <random>

#include "planner_online/grasp_matrix.hpp"
#include "planner_online/grasp_properties.hpp"
#include "support/random_grasps.hpp"

using namespace graspd::online;

TEST_CASE("G times contact-frame forces is the net force and moment about the centre") {
  std::mt19937 rng(5);
  const auto contacts = graspd::testing::randomEllipsoidContacts(rng, 4, Vector3(0.03, 0.05, 0.07));
  const Vector3 c(0.004, -0.01, 0.02);
  const Eigen::MatrixXd g = graspMatrix(contacts, c, ContactModel::HardFinger);
  REQUIRE(g.rows() == 6);
  REQUIRE(g.cols() == 12);
  Eigen::VectorXd lambda = Eigen::VectorXd::Random(12);
  Vector6 direct = Vector6::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vector3 f =
        ContactFrame::fromNormal(contacts[i].normal).rotation() * lambda.segment<3>(3 * i);
    direct.head<3>() += f;
    direct.tail<3>() += (contacts[i].position - c).cross(f);
  }
  REQUIRE((g * lambda - direct).norm() < 1e-14);
}

TEST_CASE("selected G is the complete G restricted by the contact model") {
  const std::vector<Contact> contacts = {{Vector3(0.02, 0, 0), Vector3(-1, 0, 0)},
                                         {Vector3(-0.02, 0, 0), Vector3(1, 0, 0)}};
  const Eigen::MatrixXd complete = completeGraspMatrix(contacts, Vector3::Zero());
  REQUIRE(complete.cols() == 12);
  const Eigen::MatrixXd soft = graspMatrix(contacts, Vector3::Zero(), ContactModel::SoftFinger);
  REQUIRE(soft.cols() == 8);
  REQUIRE((soft.col(3) - complete.col(3)).norm() == 0.0);  // m_n of contact 0
  REQUIRE((soft.col(7) - complete.col(9)).norm() == 0.0);  // m_n of contact 1
  // Torsion about the normal is the pure moment n̂.
  REQUIRE((soft.col(3).tail<3>() - Vector3(-1, 0, 0)).norm() < 1e-15);
  const Eigen::MatrixXd pwof = graspMatrix(contacts, Vector3::Zero(), ContactModel::Frictionless);
  REQUIRE(pwof.cols() == 2);
  REQUIRE((pwof.col(0).head<3>() - Vector3(-1, 0, 0)).norm() < 1e-15);
}

TEST_CASE("partial grasp matrix maps the object twist to the contact twist (seed eq. 2.5)") {
  const Contact contact{Vector3(0.03, -0.01, 0.02), Vector3(0, 0, -1)};
  const Vector3 c(0.01, 0.0, 0.0);
  const Matrix6 gi = partialGraspMatrix(contact, c);
  const Vector3 v(0.1, -0.2, 0.05), omega(0.3, 0.1, -0.4);
  Vector6 twist;
  twist << v, omega;
  // Velocity of the object point at the contact: v + ω × (p − c), expressed in {C}_i.
  const Matrix3 r = ContactFrame::fromNormal(contact.normal).rotation();
  Vector6 expected;
  expected << r.transpose() * (v + omega.cross(contact.position - c)), r.transpose() * omega;
  REQUIRE((gi.transpose() * twist - expected).norm() < 1e-15);
}

TEST_CASE("grasp classification: two hard fingers are indeterminate, three are not") {
  const std::vector<Contact> two = {{Vector3(0.02, 0, 0), Vector3(-1, 0, 0)},
                                    {Vector3(-0.02, 0, 0), Vector3(1, 0, 0)}};
  const Eigen::MatrixXd j_two = Eigen::MatrixXd::Identity(6, 6);
  const GraspClassification c2 =
      classifyGrasp(graspMatrix(two, Vector3::Zero(), ContactModel::HardFinger), j_two);
  REQUIRE(c2.null_gt == 1);  // rotation about the line through both contacts
  REQUIRE(c2.indeterminate());
  REQUIRE(c2.null_g == 1);  // the squeeze along the line
  REQUIRE(c2.graspable());
  REQUIRE_FALSE(c2.redundant());

  auto three = two;
  three.push_back({Vector3(0, 0.02, 0), Vector3(0, -1, 0)});
  const GraspClassification c3 =
      classifyGrasp(graspMatrix(three, Vector3::Zero(), ContactModel::HardFinger),
                    Eigen::MatrixXd::Identity(9, 12));
  REQUIRE(c3.null_gt == 0);
  REQUIRE(c3.null_g == 3);  // 9 − 6 internal forces
  REQUIRE(c3.null_j == 3);  // 12 joints driving 9 contact components
  REQUIRE(c3.redundant());
}

TEST_CASE("null-space bases are orthonormal and annihilated") {
  std::mt19937 rng(9);
  const auto contacts = graspd::testing::randomEllipsoidContacts(rng, 5, Vector3(0.03, 0.03, 0.03));
  const Eigen::MatrixXd g = graspMatrix(contacts, Vector3::Zero(), ContactModel::HardFinger);
  const Eigen::MatrixXd e = nullSpaceBasis(g);
  REQUIRE(e.cols() == 15 - 6);
  REQUIRE((g * e).norm() < 1e-13);
  REQUIRE((e.transpose() * e - Eigen::MatrixXd::Identity(e.cols(), e.cols())).norm() < 1e-12);
}

TEST_CASE("control conditions of seed 2.5.2 on fully actuated and under-actuated fingers") {
  const std::vector<Contact> three = {{Vector3(0.02, 0, 0), Vector3(-1, 0, 0)},
                                      {Vector3(-0.02, 0.005, 0), Vector3(1, 0, 0)},
                                      {Vector3(0, 0.02, 0.01), Vector3(0, -1, 0)}};
  const Eigen::MatrixXd g = graspMatrix(three, Vector3::Zero(), ContactModel::HardFinger);
  // Three joints per contact driving each contact point in every direction.
  const ControlConditions full = controlConditions(g, Eigen::MatrixXd::Identity(9, 9));
  REQUIRE(full.controlsObjectMotion());
  REQUIRE(full.controlsInternalForces());
  // Only contacts 0 and 1 actuated, each by one joint along its normal: N(Jᵀ) is 7-D, N(G)
  // 3-D in a 9-D space, so at least one internal force escapes the joints.
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(9, 2);
  j(0, 0) = 1.0;
  j(3, 1) = 1.0;
  const ControlConditions weak = controlConditions(g, j);
  REQUIRE(weak.rank_gj == 2);
  REQUIRE_FALSE(weak.controlsObjectMotion());
  REQUIRE(weak.null_g_cap_null_jt == 1);
  REQUIRE_FALSE(weak.controlsInternalForces());
}
