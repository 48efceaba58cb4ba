// The control-loop side: flexible-joint law, tactile centre of force, contact detection,
// fingertip mapping and contact stop — values by hand, and zero allocations per call.
#include <catch2/catch.hpp>

#include <malloc.h>
#include <array>
#include <cmath>
#include <cstdlib>
#include <new>
#include <span>

#include "config/hand_config.hpp"
#include "planner_online/contact_detector.hpp"
#include "planner_online/contact_stop.hpp"
#include "planner_online/fingertip_mapping.hpp"
#include "planner_online/flexible_joint_law.hpp"
#include "planner_online/tactile_centroid.hpp"
#include "support/allocation_guard.hpp"
#include "support/config_paths.hpp"

using namespace graspd::online;
using graspd::testing::AllocationGuard;
using graspd::testing::configPath;

namespace {

FlexibleJointLaw dlrLaw(bool at_origin) {
  const auto hand = graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml"));
  std::vector<FingerKinematics> fingers;
  std::vector<Eigen::VectorXd> stiffness;
  for (FingerModel model : hand.model.fingers) {
    if (at_origin) model.base = Eigen::Isometry3d::Identity();
    fingers.emplace_back(model);
    Eigen::VectorXd k(3);
    for (int j = 0; j < 3; ++j) k[j] = hand.joints[j].stiffness;
    stiffness.push_back(k);
  }
  return FlexibleJointLaw(std::move(fingers), std::move(stiffness));
}

// The DLR/HIT II's layout: five fingers of three actuated joints.
JointLayout fiveByThree() {
  const std::array<int, 5> joints{3, 3, 3, 3, 3};
  return JointLayout(joints);
}

}  // namespace

TEST_CASE("flexible-joint law on a hand-computed straight finger") {
  FlexibleJointLaw law = dlrLaw(true);
  REQUIRE(law.jointCount() == 15);
  double q[15] = {};
  Vector3 forces[5] = {Vector3(0, 0, 1), Vector3::Zero(), Vector3::Zero(), Vector3::Zero(),
                       Vector3::Zero()};
  double theta[15], tau[15];
  // No gravity: Jᵀf for a 1 N push along +z at 105 mm: flexion 1 lever 0.105 m, coupled flexion
  // 2 levers 0.05 + 0.025 m; K = (2, 2, 1.5) N·m/rad from config.
  REQUIRE(law.compute(q, forces, Vector3::Zero(), theta, tau) == CycleStatus::Ok);
  REQUIRE(theta[0] == Approx(0.0).margin(1e-15));
  REQUIRE(theta[1] == Approx(0.105 / 2.0).epsilon(1e-12));
  REQUIRE(theta[2] == Approx(0.075 / 1.5).epsilon(1e-12));
  for (int j = 3; j < 15; ++j) REQUIRE(theta[j] == 0.0);
  // With gravity along −z the motors also hold the links: θ − q = K⁻¹(g(q) + Jᵀf).
  REQUIRE(law.compute(q, forces, Vector3(0, 0, -9.81), theta, tau) == CycleStatus::Ok);
  REQUIRE(tau[1] ==
          Approx(0.105 + 9.81 * (0.040 * 0.0275 + 0.020 * 0.0675 + 0.015 * 0.0925)).epsilon(1e-12));
  REQUIRE(theta[4] == Approx(tau[4] / 2.0).epsilon(1e-12));
}

namespace {

// A finger as a physical flexible-joint system, written without the law or the library's
// gravity and Jacobian: link q driven by the springs K(θ − q) against gravity (−∂V/∂q by
// central differences of the potential energy) and the object's push back on the fingertip,
// −f (Jᵀ by central differences of the tip position), with unit inertia and damping; explicit
// integration until the link settles.
Eigen::Vector3d settleLinks(FingerKinematics chain, const Eigen::Vector3d& stiffness,
                            const double* theta, Eigen::Vector3d q, const Vector3& force,
                            const Vector3& gravity) {
  const double h = 1e-7;
  auto energy = [&](const Eigen::Vector3d& x) {
    updateChecked(chain, x);
    return chain.potentialEnergy(gravity);
  };
  auto tip = [&](const Eigen::Vector3d& x) {
    updateChecked(chain, x);
    return Vector3(chain.tipPosition());
  };
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  const double dt = 2e-4, inertia = 1e-3, damping = 0.1;  // kg·m², N·m·s/rad: settles in ~0.1 s
  for (int step = 0; step < 10000; ++step) {              // 2 s
    Eigen::Vector3d load;  // −∂V/∂q − Jᵀ f: what gravity and the object do to the links
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d up = q, down = q;
      up[k] += h;
      down[k] -= h;
      load[k] = -(energy(up) - energy(down)) / (2 * h) - force.dot(tip(up) - tip(down)) / (2 * h);
    }
    const Eigen::Vector3d spring =
        stiffness.cwiseProduct(Eigen::Map<const Eigen::Vector3d>(theta) - q);
    velocity += dt * (spring + load - damping * velocity) / inertia;
    q += dt * velocity;
  }
  return q;
}

}  // namespace

TEST_CASE("flexible-joint law: a simulated finger settles where the law put it") {
  // θ from the law for a posture q* and a force f on the object; the simulated links, released
  // from the open posture, must come to rest at q* — only if θ − q* is K⁻¹(g + Jᵀf) with the
  // right signs (the seed's printed −Jᵀf with f on the object would park them elsewhere).
  FlexibleJointLaw law = dlrLaw(false);
  const auto hand = graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml"));
  double q[15];
  for (int j = 0; j < 15; ++j) q[j] = 0.1 + 0.05 * (j % 3) + 0.01 * j;  // within the limits
  Vector3 forces[5];
  for (int f = 0; f < 5; ++f) forces[f] = Vector3(0.5 + 0.1 * f, -0.3, 0.8);  // N, on the object
  const Vector3 gravity(0.0, -4.0, -8.9);
  double theta[15];
  REQUIRE(law.compute(q, forces, gravity, theta) == CycleStatus::Ok);
  for (int f = 0; f < 5; ++f) {
    INFO("finger " << f);
    Eigen::Vector3d k;
    for (int j = 0; j < 3; ++j) k[j] = hand.joints[j].stiffness;
    const Eigen::Vector3d settled =
        settleLinks(FingerKinematics(hand.model.fingers[f]), k, theta + 3 * f,
                    Eigen::Vector3d::Zero(), forces[f], gravity);
    CHECK((settled - Eigen::Map<const Eigen::Vector3d>(q + 3 * f)).norm() < 1e-6);
    // With the contact term's sign flipped the links settle visibly elsewhere.
    double wrong[3];
    Vector3 flipped[5];  // Eigen vectors are not zeroed by {}: zero them
    for (Vector3& v : flipped) v.setZero();
    flipped[f] = -forces[f];
    double theta_flipped[15];
    REQUIRE(law.compute(q, flipped, gravity, theta_flipped) == CycleStatus::Ok);
    for (int j = 0; j < 3; ++j) wrong[j] = theta_flipped[3 * f + j];
    const Eigen::Vector3d elsewhere = settleLinks(FingerKinematics(hand.model.fingers[f]), k, wrong,
                                                  Eigen::Vector3d::Zero(), forces[f], gravity);
    CHECK((elsewhere - Eigen::Map<const Eigen::Vector3d>(q + 3 * f)).norm() > 1e-2);
  }
}

TEST_CASE("the allocation guard sees every path to the heap") {
  // A sink the compiler cannot see through, so no allocation is optimised away.
  static void* volatile sink = nullptr;
  auto counted = [](auto&& allocate) {
    const AllocationGuard guard;
    allocate();
    return guard.allocations();
  };
  CHECK(counted([] {
          sink = std::malloc(24);
          std::free(sink);
        }) >= 1);
  CHECK(counted([] {
          sink = std::calloc(3, 8);
          std::free(sink);
        }) >= 1);
  CHECK(counted([] {
          sink = std::realloc(nullptr, 40);
          std::free(sink);
        }) >= 1);
  CHECK(counted([] {
          sink = std::aligned_alloc(64, 128);
          std::free(sink);
        }) >= 1);
  CHECK(counted([] {
          void* p = nullptr;
          if (posix_memalign(&p, 64, 96) == 0) sink = p;
          std::free(p);
        }) >= 1);
  CHECK(counted([] {
          sink = memalign(32, 64);
          std::free(sink);
        }) >= 1);
  CHECK(counted([] {
          sink = valloc(64);
          std::free(sink);
        }) >= 1);
  CHECK(counted([] {
          sink = new double(1.0);
          delete static_cast<double*>(sink);
        }) >= 1);
  CHECK(counted([] {
          sink = new double[7];
          delete[] static_cast<double*>(sink);
        }) >= 1);
  struct alignas(64) Wide {
    double v[8];
  };
  CHECK(counted([] {
          sink = new Wide;
          delete static_cast<Wide*>(sink);
        }) >= 1);
  CHECK(counted([] {
          sink = new (std::nothrow) Wide[2];
          delete[] static_cast<Wide*>(sink);
        }) >= 1);
  CHECK(counted([] {
          Eigen::MatrixXd m(9, 9);
          sink = m.data();
        }) >= 1);
  CHECK(counted([] {}) == 0);
}

TEST_CASE("flexible-joint law rejects non-finite input with a status, not an exception") {
  FlexibleJointLaw law = dlrLaw(false);
  double q[15] = {};
  q[7] = std::nan("");
  Vector3 forces[5] = {};
  double theta[15];
  REQUIRE(law.compute(q, forces, Vector3(0, 0, -9.81), theta) == CycleStatus::NonFiniteInput);
}

TEST_CASE("centre of force of hand-made pressure patterns") {
  const TactileGeometry g{0.004, 0.003};
  std::uint8_t s[16] = {};
  REQUIRE_FALSE(centreOfForce(s, 5, g).valid);
  s[4 * 1 + 2] = 200;  // row 1, column 2
  CentreOfForce c = centreOfForce(s, 10, g);
  REQUIRE(c.valid);
  REQUIRE(c.x == Approx(2 * 0.004));
  REQUIRE(c.y == Approx(1 * 0.003));
  REQUIRE(c.load == 190.0);
  std::uint8_t two[16] = {};
  two[0] = 100;  // (0, 0)
  two[3] = 50;   // (3, 0)
  c = centreOfForce(two, 0, g);
  REQUIRE(c.x == Approx(0.004 * 3 * 50.0 / 150.0));
  REQUIRE(c.y == 0.0);
  std::uint8_t uniform[16];
  for (auto& v : uniform) v = 40;
  c = centreOfForce(uniform, 20, g);
  REQUIRE(c.x == Approx(1.5 * 0.004));
  REQUIRE(c.y == Approx(1.5 * 0.003));
  REQUIRE(c.load == 16 * 20.0);
  // Sensels at the floor contribute nothing.
  std::uint8_t floor_only[16];
  for (auto& v : floor_only) v = 12;
  REQUIRE_FALSE(centreOfForce(floor_only, 12, g).valid);
}

TEST_CASE("contact detection debounces spikes and holds through the hysteresis band") {
  ContactDetector d(ContactDetector::Config{60.0, 25.0, 3});
  REQUIRE_FALSE(d.update(255));  // one noisy frame
  REQUIRE_FALSE(d.update(0));
  REQUIRE_FALSE(d.update(80));
  REQUIRE_FALSE(d.update(80));
  REQUIRE(d.update(80));  // third frame in a row
  REQUIRE(d.update(40));  // between off and on: stays in contact
  REQUIRE(d.update(10));
  REQUIRE(d.update(10));
  REQUIRE(d.update(70));  // the release streak is broken
  REQUIRE(d.update(10));
  REQUIRE(d.update(10));
  REQUIRE_FALSE(d.update(10));  // released after three quiet frames
}

TEST_CASE("the synthetic fingertip cloud is what its file says") {
  const FingertipCloud cloud =
      graspd::config::loadFingertipCloud(configPath("hands/dlr_hit2_fingertip.json"));
  REQUIRE(cloud.nodes.cols() > 1000);
  // The pad: a cylinder of 8 mm about the line x = −8 mm, y = 0 (parallel to the distal axis),
  // the active region's centre at the frame origin (the hand model's tip), 7.7 mm from the
  // pad's end (2 mm + 1.5 pitches).
  for (int n = 0; n < cloud.nodes.cols(); ++n) {
    REQUIRE((cloud.nodes.col(n).head<2>() + Eigen::Vector2d(0.008, 0.0)).norm() ==
            Approx(0.008).epsilon(1e-4));       // on the 8 mm pad cylinder
    REQUIRE(cloud.nodes(0, n) >= -0.008 - 1e-6);  // closing half only
    REQUIRE(cloud.nodes(2, n) <= 0.0077 + 1e-9);  // behind the pad's end
  }
}

TEST_CASE(
    "fingertip mapping: the table equals a brute-force eq. 6.1 and sensels land where they are "
    "wrapped") {
  const FingertipCloud cloud =
      graspd::config::loadFingertipCloud(configPath("hands/dlr_hit2_fingertip.json"));
  const FingertipMap map(cloud);
  // Eq. 6.1 by brute force, written here: the node whose distances to the four corner nodes
  // best match the centroid's distances to the four corner sensels (least squares).
  auto cost = [&](int node, const Eigen::Vector2d& c) {
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double on_tip = (cloud.nodes.col(node) - cloud.nodes.col(cloud.corner_nodes[k])).norm();
      const double on_array = (c - cloud.corner_array[k]).norm();
      sum += (on_tip - on_array) * (on_tip - on_array);
    }
    return sum;
  };
  for (int k = 0; k < 200; ++k) {
    const double x = 0.0114 * ((k * 37) % 100) / 100.0, y = 0.0114 * ((k * 61) % 100) / 100.0;
    const Eigen::Vector2d c = map.cellCentre(x, y);  // the table answers for its cell's centre
    double best = HUGE_VAL;
    for (int n = 0; n < cloud.nodes.cols(); ++n) best = std::min(best, cost(n, c));
    INFO("centroid " << x << ", " << y);
    REQUIRE(cost(map.nodeFor(x, y), c) == Approx(best).margin(1e-18));
    // …and the cell centre is within half a cell (0.125 mm per axis) of the centroid.
    REQUIRE((c - Eigen::Vector2d(x, y)).cwiseAbs().maxCoeff() <= 0.125e-3 + 1e-12);
  }
  // Sensel (i, j) is wrapped at arc (i − 1.5)·pitch and 2 mm + j·pitch behind the tip. Chords on
  // the 8 mm pad are up to ~1 mm shorter than arcs over the array (the seed's eq. 6.1 assumes
  // them equal), and nodes are 0.5 mm apart: 1.5 mm bounds the mapping error.
  const double pitch = 0.0038, r = 0.008;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double phi = (i - 1.5) * pitch / r;
      const Vector3 wrapped(r * (std::cos(phi) - 1.0), r * std::sin(phi), 0.0077 - (0.002 + j * pitch));
      const Vector3 mapped = map.nodePosition(map.nodeFor(i * pitch, j * pitch));
      INFO("sensel " << i << "," << j);
      REQUIRE((mapped - wrapped).norm() < 1.5e-3);
    }
  }
}

TEST_CASE("tactile contact point in the hand frame through forward kinematics") {
  const auto hand = graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml"));
  const FingertipMap map(
      graspd::config::loadFingertipCloud(configPath("hands/dlr_hit2_fingertip.json")));
  FingerKinematics finger(hand.model.fingers[1]);
  const double q[3] = {0.1, 0.6, 0.4};
  REQUIRE(finger.update(q) == CycleStatus::Ok);
  // The centre of the array (sensel 1.5, 1.5) is the pad point the hand model calls its tip, the
  // fingertip frame's origin; one pitch along the rows (y) is 3.8 mm back along the frame's z.
  const double mid = 1.5 * 0.0038;
  const Vector3 p = contactPointInHand(finger, map, mid, mid);
  const Eigen::Isometry3d& tip = finger.frame(4);
  REQUIRE((p - tip * Vector3::Zero()).norm() < 1.0e-3);
  const Vector3 expected = tip * Vector3(0.0, 0.0, -0.0038);
  const Vector3 p_row = contactPointInHand(finger, map, mid, mid + 0.0038);
  REQUIRE((p_row - expected).norm() < 1.0e-3);
  // Gravity seen from a hand turned 90° about world x: world −z is the hand's −y.
  const Vector3 g =
      gravityInHand(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitX())));
  REQUIRE((g - Vector3(0, -9.81, 0)).norm() < 1e-12);
}

TEST_CASE("contact stop freezes each finger where it touched and says when and why") {
  ContactStopDetector stop(ContactStopDetector::Config{fiveByThree(), 0.05});
  double command[15];
  bool contact[5] = {};
  double residual[5] = {};
  for (std::uint64_t cycle = 0; cycle < 30; ++cycle) {
    for (int j = 0; j < 15; ++j) command[j] = 0.01 * cycle;  // the fingers keep closing
    contact[2] = cycle >= 10;
    residual[4] = cycle >= 20 ? 0.08 : 0.0;
    REQUIRE(stop.update(cycle, cycle * 0.001, contact, residual, command) == CycleStatus::Ok);
    const std::uint32_t newly = stop.newlyStopped();
    if (cycle == 10) REQUIRE(newly == (1u << 2));
    if (cycle == 20) REQUIRE(newly == (1u << 4));
  }
  REQUIRE(stop.event(2).cause == ContactStopDetector::Cause::Tactile);
  REQUIRE(stop.event(2).cycle == 10);
  REQUIRE(stop.event(2).time_s == Approx(0.010));
  REQUIRE(stop.event(4).cause == ContactStopDetector::Cause::TorqueResidual);
  for (int j = 6; j < 9; ++j) REQUIRE(command[j] == Approx(0.10));    // finger 2 frozen at cycle 10
  for (int j = 12; j < 15; ++j) REQUIRE(command[j] == Approx(0.20));  // finger 4 frozen at cycle 20
  REQUIRE(command[0] == Approx(0.29));                                // finger 0 still closing
  REQUIRE_FALSE(stop.allStopped());
}

TEST_CASE("contact stop given the link angles keeps a share of the spring's deflection, and that share is checked") {
  // θ_frozen = q + r·(θ − q) for the finger that stops; the others keep their commands.
  ContactStopDetector stop(ContactStopDetector::Config{fiveByThree(), 0.0, 0.25});
  double command[15], link[15];
  for (int j = 0; j < 15; ++j) {
    command[j] = 0.5;
    link[j] = 0.3 + 0.01 * j;
  }
  bool contact[5] = {false, true, false, false, false};
  REQUIRE(stop.update(0, 0.0, contact, {}, command, link) == CycleStatus::Ok);
  for (int j = 3; j < 6; ++j) CHECK(command[j] == Approx(link[j] + 0.25 * (0.5 - link[j])).margin(1e-15));
  CHECK(command[0] == 0.5);
  // Frozen there: a later command and moved links change nothing for that finger.
  for (int j = 0; j < 15; ++j) {
    command[j] = 0.9;
    link[j] = 0.0;
  }
  REQUIRE(stop.update(1, 0.001, contact, {}, command, link) == CycleStatus::Ok);
  CHECK(command[4] == Approx(0.34 + 0.25 * (0.5 - 0.34)).margin(1e-15));
  const double short_link[3] = {0.0, 0.0, 0.0};
  CHECK(stop.update(2, 0.002, contact, {}, command, short_link) == CycleStatus::WrongSize);
  for (const double bad : {-0.1, 1.5})
    CHECK_THROWS_WITH(ContactStopDetector(ContactStopDetector::Config{fiveByThree(), 0.0, bad}),
                      Catch::Contains("kept_deflection"));
}

TEST_CASE("the control-loop calls allocate nothing") {
  FlexibleJointLaw law = dlrLaw(false);
  const FingertipMap map(
      graspd::config::loadFingertipCloud(configPath("hands/dlr_hit2_fingertip.json")));
  ContactDetector detectors[5];
  ContactStopDetector stop(ContactStopDetector::Config{fiveByThree(), 0.05});
  double q[15], theta[15], tau[15];
  for (int j = 0; j < 15; ++j) q[j] = 0.3 + 0.01 * j;
  Vector3 forces[5];
  for (auto& f : forces) f = Vector3(0.5, -0.2, 1.0);
  std::uint8_t sensels[16];
  for (int k = 0; k < 16; ++k) sensels[k] = static_cast<std::uint8_t>(20 + 10 * k);
  bool contact[5];
  double residual[5] = {};
  int node_sum = 0;

  int failures = 0;
  AllocationGuard guard;
  for (int cycle = 0; cycle < 100; ++cycle) {
    failures += law.compute(q, forces, Vector3(0, 0, -9.81), theta, tau) != CycleStatus::Ok;
    for (int f = 0; f < 5; ++f) {
      const CentreOfForce c = centreOfForce(sensels, 15, TactileGeometry{});
      contact[f] = detectors[f].update(c.load);
      node_sum += map.nodeFor(c.x, c.y);
    }
    failures += stop.update(static_cast<std::uint64_t>(cycle), cycle * 0.001, contact, residual,
                            theta) != CycleStatus::Ok;
  }
  REQUIRE(guard.allocations() == 0);
  REQUIRE(failures == 0);
  REQUIRE(node_sum > 0);
  REQUIRE(stop.allStopped());
}

TEST_CASE("the allocation guard does see allocations") {
  AllocationGuard guard;
  Eigen::VectorXd v(100);             // Eigen's heap path (malloc)
  auto p = std::make_unique<int>(3);  // operator new
  v.setConstant(*p);
  REQUIRE(guard.allocations() >= 2);
}
