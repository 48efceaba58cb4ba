// The mock world's physics against hand calculations: a released object falls at g; a finger
// pressed past contact settles where K(θ − q) balances gravity and the contact force (checked
// with a finite-difference Jacobian and gravity from the potential energy); a pinch with too
// little normal force slips at the acceleration Coulomb friction leaves, one with enough holds;
// a push within static friction leaves a box at rest; a rolling cylinder slows by its rolling
// resistance; the wrist turns at its speed limit.
#include <cmath>

#include <catch2/catch.hpp>

#include "mocks/arm_simulation.hpp"
#include "mocks/rigid_object.hpp"
#include "mocks/world_simulation.hpp"
#include "planner/object_shape.hpp"
#include "config/document_file.hpp"
#include "finger_statics.hpp"
#include "support/mock_world_config.hpp"

using namespace graspd;
using mocks::Vector3;

TEST_CASE("An object released in the air falls at g", "[mocks][physics]") {
  mocks::WorldConfig config = testing::privateWorldConfig();
  config.object.table_height.reset();
  config.wrist.translation() = Vector3(-1.0, 0.0, 1.0);  // the hand far away
  mocks::WorldSimulation world(config);
  const double z0 = world.object().pose().translation().z();
  const int steps = static_cast<int>(0.2 / world.stepSize());
  for (int i = 0; i < steps; ++i) world.step();
  const double t = steps * world.stepSize();
  // Semi-implicit Euler gives −g·dt²·n(n+1)/2: within (n+1)/n of ½gt², i.e. 0.05 % here.
  CHECK(world.object().pose().translation().z() - z0 == Approx(-0.5 * 9.81 * t * t).epsilon(1e-3));
  CHECK(world.object().velocity().z() == Approx(-9.81 * t).epsilon(1e-3));
}

TEST_CASE("An object on the table rests on it", "[mocks][physics]") {
  mocks::WorldConfig config = testing::privateWorldConfig();
  config.wrist.translation() = Vector3(-1.0, 0.0, 1.0);
  mocks::WorldSimulation world(config);
  for (int i = 0; i < 5000; ++i) world.step();  // 0.5 s
  // Weight 0.981 N on the table's penalty springs: it sinks by about mg/k_total, < 1 mm.
  CHECK(world.object().pose().translation().z() == Approx(0.25).margin(1e-3));
  CHECK(world.object().velocity().norm() < 1e-3);
}

TEST_CASE("A finger pressed past contact settles where K(θ − q) balances gravity and the contact", "[mocks][physics]") {
  mocks::WorldConfig config = testing::privateWorldConfig();
  config.object.friction = 0.0;  // frictionless: the contact force is along the normal only
  config.object.table_height.reset();
  config.wrist = Eigen::Isometry3d::Identity();
  const int finger = 1;  // index
  const std::vector<double> q_touch = {0.0, 0.6, 0.5};
  // Where the fingertip is at q_touch, and which way it moves as the flexions grow.
  online::FingerKinematics chain(config.hand.model.fingers[finger]);
  // The fingertip's contact sphere: its surface through the chain's tip point, its centre one
  // contact radius inside along the pad's normal there — about the fingertip frame's +x (the
  // synthetic pad of scripts/make_fingertip_cloud.py is centred on the tip, facing +x; the mock
  // fits the normal to the cloud's nodes, so it is checked to 0.1 mm and then used as it is).
  const Vector3 centre_in_tip = mocks::HandSimulation(config.hand, config.hand_settings).contactCentre(finger);
  CHECK((centre_in_tip - Vector3(-config.hand_settings.contact_radius, 0.0, 0.0)).norm() < 1e-4);
  const auto sphere_centre = [&] { return chain.point(4, centre_in_tip); };
  // A fixed sphere just touched by the fingertip's contact sphere at q_touch.
  const double radius = 0.03;
  const double contact_radius = config.hand_settings.contact_radius;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = testing::touchedSphereCentre(chain, centre_in_tip, q_touch, radius, contact_radius);
  config.object_model.model = planner::makeSphere(radius);
  config.object_model.pose = pose;
  mocks::WorldSimulation world(config);
  world.object().setFixed(true);
  std::vector<double> q0(15, 0.0);
  for (int i = 0; i < 15; ++i) q0[static_cast<std::size_t>(i)] = config.hand.model.lower[static_cast<std::size_t>(i / 3)](i % 3);
  for (int j = 0; j < 3; ++j) q0[static_cast<std::size_t>(3 * finger + j)] = q_touch[static_cast<std::size_t>(j)];
  world.hand().setPosture(q0);
  std::vector<double> theta = q0;
  theta[3 * finger + 1] += 0.25;  // command both flexions 0.25 rad further
  theta[3 * finger + 2] += 0.25;
  world.hand().setMotorCommand(theta);
  for (int i = 0; i < 20000; ++i) world.step();  // 2 s: the motors arrive, the links settle
  const auto& q = world.hand().jointPosition();
  std::vector<double> qf(q.begin() + 3 * finger, q.begin() + 3 * finger + 3);
  REQUIRE(world.contacts()[finger].touching);
  // Contact force from the penetration, computed here from the geometry alone.
  (void)chain.update(qf);
  const Vector3 centre_offset = sphere_centre() - pose.translation();
  const double penetration = radius + contact_radius - centre_offset.norm();
  REQUIRE(penetration > 0.0);
  const Vector3 force_on_finger = config.object.law.normal_stiffness * penetration * centre_offset.normalized();
  // Jacobian by central differences, gravity torques as ∂V/∂q of the potential energy.
  const auto statics = testing::fingerStatics(chain, centre_in_tip, qf, online::gravityInHand(Eigen::Quaterniond::Identity()));
  const Eigen::Matrix3d& jacobian = statics.jacobian;
  const Eigen::Vector3d& gravity_torque = statics.gravity_torque;
  const Eigen::Vector3d contact_torque = jacobian.transpose() * force_on_finger;
  for (int j = 0; j < 3; ++j) {
    const std::size_t i = static_cast<std::size_t>(3 * finger + j);
    const double spring = world.hand().stiffness(static_cast<int>(i)) * (theta[i] - q[i]);
    INFO("joint " << j << ": K(θ−q) = " << spring << ", g = " << gravity_torque(j) << ", Jᵀf_finger = " << contact_torque(j));
    // At rest: K(θ − q) − g(q) + Jᵀ f_finger = 0 (the settled residual is far below 1e-3 N·m).
    CHECK(spring - gravity_torque(j) + contact_torque(j) == Approx(0.0).margin(1e-3));
    CHECK(world.hand().jointTorque()[i] == Approx(spring));
  }
  CHECK(world.contacts()[finger].normal_force == Approx(force_on_finger.norm()).epsilon(1e-3));
  CHECK(force_on_finger.norm() > 0.5);  // the spring really pressed (about 0.25 rad·K / lever)
}

namespace {

// A 4 cm box pinched between two fixed fingertip spheres along x, each pressing `penetration`.
double pinchDrop(double penetration, double seconds, bool& slid) {
  mocks::RigidObjectSettings settings;
  settings.mass = 0.1;
  settings.friction = 0.3;
  mocks::RigidObject box(planner::makeBox(Vector3(0.02, 0.02, 0.02)), Eigen::Isometry3d::Identity(), settings);
  const double r = 0.003;
  std::vector<mocks::ContactProbe> probes = {{Vector3(0.02 + r - penetration, 0, 0), Vector3::Zero(), r},
                                             {Vector3(-0.02 - r + penetration, 0, 0), Vector3::Zero(), r}};
  std::vector<mocks::ContactState> contacts;
  slid = false;
  const double dt = 1e-4;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    box.step(dt, probes, contacts);
    slid = slid || contacts[0].sliding;
  }
  return box.pose().translation().z();
}

}  // namespace

TEST_CASE("A pinch with too little normal force slips, with enough it holds", "[mocks][physics]") {
  const double k = mocks::ContactLaw{}.normal_stiffness, mu = 0.3, m = 0.1, g = 9.81;
  SECTION("2μf_n < mg: slides down at a = g − 2μf_n/m") {
    const double penetration = 0.2e-3;  // f_n = 0.6 N, friction holds at most 0.36 N of 0.98 N
    bool slid = false;
    const double t = 0.05;
    const double drop = pinchDrop(penetration, t, slid);
    const double a = g - 2 * mu * k * penetration / m;
    CHECK(slid);
    // The stick phase before sliding (< 1 ms) delays the fall a little: 10 % tolerance.
    CHECK(drop == Approx(-0.5 * a * t * t).epsilon(0.1));
  }
  SECTION("2μf_n > mg: sticks, sagging only by the tangential springs") {
    const double penetration = 1.2e-3;  // f_n = 3.6 N, friction can hold 2.16 N
    bool slid = false;
    const double drop = pinchDrop(penetration, 0.5, slid);
    CHECK_FALSE(slid);
    // Two tangential springs carry the weight: sag mg/(2k_t) = 0.245 mm.
    CHECK(drop == Approx(-m * g / (2 * mocks::ContactLaw{}.tangential_stiffness)).margin(0.05e-3));
  }
}

namespace {

// A 4 cm cube on the table, the hand far away.
mocks::WorldConfig boxOnTable() {
  mocks::WorldConfig config = testing::privateWorldConfig();
  config.wrist.translation() = Vector3(-1.0, 0.0, 1.0);
  config.object_model.model = planner::makeBox(Vector3(0.02, 0.02, 0.02));
  config.object_model.pose = Eigen::Isometry3d::Identity();
  config.object_model.pose.translation() = Vector3(0.55, 0.0, *config.object.table_height + 0.02);
  return config;
}

}  // namespace

TEST_CASE("A push beyond the table friction slides a box, and when it ends friction stops it", "[mocks][physics]") {
  mocks::WorldSimulation world(boxOnTable());
  for (int i = 0; i < 2000; ++i) world.step();  // settle on the table
  const double x0 = world.object().pose().translation().x();
  const double m = 0.1, g = 9.81, mu = 0.3, force = 1.0, t_push = 0.1;
  world.push({Vector3(force, 0, 0), Vector3::Zero(), t_push});
  for (int i = 0; i < 10000; ++i) world.step();  // 1 s: pushed, then sliding to rest
  // Coulomb by hand: a = (F − μmg)/m for t_push, then decelerating at μg to rest.
  const double a = (force - mu * m * g) / m, v = a * t_push;
  const double expected = 0.5 * a * t_push * t_push + v * v / (2 * mu * g);  // 3.5 + 8.5 cm
  // The table's friction is regularised (viscous below a few mm/s): 10 %.
  CHECK(world.object().pose().translation().x() - x0 == Approx(expected).epsilon(0.1));
  CHECK(world.object().velocity().norm() < 1e-2);
  CHECK(std::fabs(world.object().pose().translation().y()) < 1e-3);
}

TEST_CASE("A push within the table's static friction leaves a resting box where it is", "[mocks][physics]") {
  mocks::WorldSimulation world(boxOnTable());
  for (int i = 0; i < 2000; ++i) world.step();
  const Vector3 p0 = world.object().pose().translation();
  // μ·m·g = 0.3 · 0.1 · 9.81 = 0.294 N: a 0.2 N push for 0.5 s does not move it (the regularised
  // law alone would creep 0.2 N / (20 N·s/m per support point) for the whole push).
  world.push({Vector3(0.2, 0, 0), Vector3::Zero(), 0.5});
  for (int i = 0; i < 5000; ++i) world.step();
  CHECK((world.object().pose().translation() - p0).norm() < 1e-4);
}

TEST_CASE("The wrist turns 157 degrees at its angular speed limit and stays a rotation", "[mocks][arm]") {
  mocks::ArmSimulation arm(Eigen::Isometry3d::Identity());
  wire::arm::Command c;
  c.type = wire::arm::kTypePoseCommand;
  const Eigen::Quaterniond target = Eigen::Quaterniond(-0.2029507, -0.2011245, 0.8406434, 0.4600855).normalized();
  c.pose.pose = {{0.0, 0.0, 0.0}, {target.w(), target.x(), target.y(), target.z()}};
  c.pose.max_speed = 0.1;
  c.pose.max_angular_speed = 0.5;
  arm.apply(c);
  const double angle = Eigen::Quaterniond::Identity().angularDistance(target);
  const double dt = 1e-4;
  int steps = 0;
  double worst_orthogonality = 0.0;
  while (arm.mode() == wire::arm::ArmMode::Moving && steps < 200000) {
    arm.step(dt);
    ++steps;
    const Eigen::Matrix3d r = arm.pose().linear();
    worst_orthogonality = std::max(worst_orthogonality, (r.transpose() * r - Eigen::Matrix3d::Identity()).norm());
  }
  // angle / speed, to a step: the slerp advances exactly `speed · dt` of angle each step.
  CHECK(steps * dt == Approx(angle / 0.5).margin(2 * dt));
  CHECK(Eigen::Quaterniond(arm.pose().linear()).angularDistance(target) < 1e-9);
  CHECK(worst_orthogonality < 1e-12);
}

// A lying cylinder rolling on the table slows at (2/3)·c_rr·g: a resisting torque c_rr·N·r with
// N = m g about its axis, and rolling without slip (a = r ω̇, friction F = m a at the contact):
// (I + m r²) ω̇ = −c_rr m g r with I = m r²/2 gives a = −(2/3) c_rr g. Without it, it rolls on.
namespace {
constexpr double kRollingResistance = 0.01;  // the reference run's; the other has none
}  // namespace

TEST_CASE("A rolling cylinder slows at two thirds of c_rr g and stops, without rolling resistance it rolls on", "[mocks][physics]") {
  mocks::WorldConfig config = testing::privateWorldConfig();
  config.wrist.translation() = Vector3(-1.0, 0.0, 1.0);  // the hand far away
  const double c_rr = GENERATE(kRollingResistance, 0.0);
  config.object.rolling_resistance = c_rr;
  mocks::WorldSimulation world(config);
  for (int i = 0; i < 2000; ++i) world.step();  // settle
  // 0.5 N for 0.05 s at the centre, across the axis (world y): a roll along x.
  world.push({Vector3(0.5, 0, 0), Vector3::Zero(), 0.05});
  for (int i = 0; i < 600; ++i) world.step();  // the push and 10 ms more
  const double x1 = world.object().pose().translation().x(), v1 = world.object().velocity().x();
  REQUIRE(v1 > 0.05);
  for (int i = 0; i < 30000; ++i) world.step();  // 3 s
  CAPTURE(c_rr, v1);
  // The table is a ring of support points the cylinder rolls over, not a line: each bump trades
  // some speed back and forth (v varies ±15 % along the way), so the distance is bounded, not
  // matched: v1²/(2a) = 4.0 cm here.
  const double stopping = v1 * v1 / (2.0 * 2.0 / 3.0 * kRollingResistance * 9.81);
  const double rolled = world.object().pose().translation().x() - x1;
  if (c_rr > 0.0) {
    CHECK(rolled > 0.8 * stopping);
    CHECK(rolled < 1.6 * stopping);
    CHECK(world.object().velocity().norm() < 1e-3);
  } else {
    CHECK(rolled > 3.0 * stopping);  // 3 s at about v1
    CHECK(world.object().velocity().x() > 0.5 * v1);
  }
}

TEST_CASE("The world file's rolling resistance is a coefficient in [0, 1], refused by name otherwise", "[mocks][config]") {
  const std::string path = std::string(GRASPD_SOURCE_DIR) + "/config/sim/mock_world.yaml";
  config::Json doc = config::readDocumentFile(path);
  const std::string base = std::string(GRASPD_SOURCE_DIR) + "/config/sim";
  CHECK(mocks::parseWorldConfig(doc, base).object.rolling_resistance == 0.01);  // as the file says
  for (const config::Json& bad : {config::Json(-0.1), config::Json(1.5), config::Json("high")}) {
    doc["object"]["rolling_resistance"] = bad;
    CAPTURE(bad.dump());
    CHECK_THROWS_WITH(mocks::parseWorldConfig(doc, base), Catch::Contains("object.rolling_resistance"));
  }
}
