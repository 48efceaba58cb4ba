// The MuJoCo world (physics.engine: mujoco) against the same hand calculations as the penalty
// world's tests: a dropped cylinder rests on the table at its radius; a finger pressed on a fixed
// sphere settles where K(θ − q) balances gravity and the contact force MuJoCo reports (a
// finite-difference Jacobian and gravity from the potential energy, independent of MuJoCo); a
// pinch with too little normal force slides at the acceleration Coulomb's law leaves, one with
// enough holds. And the generated model: one actuator per actuated joint with kp = K, the
// coupling as an equality, the fingertip frames where the DH chain puts them.
#include <cmath>
#include <fstream>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "config/document_file.hpp"
#include "mocks/fingertip_sphere.hpp"
#include "mocks/mjcf_model.hpp"
#include "mocks/mujoco_simulation.hpp"
#include "planner/object_shape.hpp"
#include "finger_statics.hpp"
#include "support/mock_world_config.hpp"
#include "daemon/scratch_directory.hpp"

using namespace graspd;
using mocks::Vector3;

namespace {

mocks::WorldConfig mujocoConfig() {
  mocks::WorldConfig config = testing::privateWorldConfig();
  config.engine = mocks::PhysicsEngine::Mujoco;
  return config;
}

// The hand's lower limits: the fingers open, clear of everything at the start pose.
std::vector<double> lowerPosture(const mocks::WorldConfig& config) {
  std::vector<double> q;
  for (const auto& lower : config.hand.model.lower)
    for (Eigen::Index j = 0; j < lower.size(); ++j) q.push_back(lower(j));
  return q;
}

}  // namespace

TEST_CASE("MuJoCo: the generated model is the hand file's: actuators with kp = K, the coupling, the fingertip frames", "[mocks][mujoco]") {
  mocks::WorldConfig config = mujocoConfig();
  config.wrist.translation() = Vector3(-1.0, 0.0, 1.0);
  config.wrist.linear() = Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  mocks::MujocoSimulation world(config);
  REQUIRE(world.jointCount() == 15);
  REQUIRE(world.fingerCount() == 5);
  // A posture inside the limits; the fingertip frames MuJoCo computes against the DH chain's.
  std::vector<double> q = lowerPosture(config);
  for (std::size_t i = 0; i < q.size(); ++i) q[i] += 0.1 + 0.02 * static_cast<double>(i % 3);
  world.setPosture(q);
  for (int f = 0; f < 5; ++f) {
    online::FingerKinematics chain(config.hand.model.fingers[static_cast<std::size_t>(f)]);
    (void)chain.update(std::span<const double>(q.data() + 3 * f, 3));
    const Eigen::Isometry3d expected = config.wrist * chain.frame(4);
    const Eigen::Isometry3d got = world.fingertipFrame(f);
    CAPTURE(f);
    CHECK((got.translation() - expected.translation()).norm() < 1e-9);
    CHECK((got.linear() - expected.linear()).norm() < 1e-9);
  }
  // The spring: K(θ − q) is what MuJoCo's position actuator applies with kp = K, ctrl = θ.
  std::vector<double> theta = q;
  theta[4] += 0.2;
  world.setMotorCommand(theta);
  world.step();
  const double moved = world.motorPosition()[4] - q[4];
  CHECK(moved == Approx(config.hand_settings.motor_speed * world.stepSize()).epsilon(1e-9));  // the motor speed limit
  CHECK(world.jointTorque()[4] == Approx(config.hand.joints[1].stiffness * (world.motorPosition()[4] - world.jointPosition()[4])));
  // The coupled distal row follows flexion 2 one to one (MuJoCo's equality, made stiff: 1 mrad).
  for (int i = 0; i < 2000; ++i) world.step();
  CHECK(world.couplingDeviation() < 1e-3);
  CHECK(world.handPartContacts().with_table == 0);  // the hand far from the table
  const std::string mjcf = mocks::mjcfFromWorld(config);
  CHECK(mjcf.find("polycoef=\"0 1 0 0 0\"") != std::string::npos);
  CHECK(mjcf.find("cone=\"elliptic\"") != std::string::npos);
}

TEST_CASE("MuJoCo: the model mock_world --write-model writes is one MuJoCo loads from disk", "[mocks][mujoco]") {
  const mocks::WorldConfig config = mujocoConfig();
  testing::ScratchDirectory dir("mjcf");
  const std::string path = dir.file("scene.xml");
  std::ofstream(path) << mocks::mjcfFromWorld(config);
  char error[1000] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  INFO(error);
  REQUIRE(model != nullptr);
  // 5 fingers × (base + 5 rows), the wrist, the object and the world; 15 motors; the object's
  // free joint (7 qpos) and 5 × 4 hinges.
  CHECK(model->nbody == 5 * 6 + 3);
  CHECK(model->nu == 15);
  CHECK(model->nq == 7 + 20);
  CHECK(model->neq == 5);  // the distal couplings
  CHECK(model->opt.cone == mjCONE_ELLIPTIC);
  mj_deleteModel(model);
}

TEST_CASE("MuJoCo: the hand's links meet the table, which the sheet does not see", "[mocks][mujoco]") {
  mocks::WorldConfig config = mujocoConfig();
  // The fingers pointing down (+z of {H} turned to −z), the wrist 15 cm over the table: the
  // straight fingers reach 0.11 + 0.105 m below it.
  config.wrist.linear() = Eigen::AngleAxisd(M_PI, Vector3::UnitX()).toRotationMatrix();
  config.wrist.translation() = Vector3(0.3, 0.3, *config.object.table_height + 0.15);
  mocks::MujocoSimulation world(config);
  for (int i = 0; i < 200; ++i) world.step();
  CHECK(world.handPartContacts().with_table > 0);
  for (const mocks::ContactState& c : world.contacts()) CHECK_FALSE(c.touching);  // the pads touch no object
}

TEST_CASE("MuJoCo: a dropped cylinder comes to rest on the table at its radius", "[mocks][mujoco]") {
  mocks::WorldConfig config = mujocoConfig();
  config.wrist.translation() = Vector3(-1.0, 0.0, 1.0);  // the hand far away
  Eigen::Isometry3d pose = config.object_model.pose;
  pose.translation().z() += 0.05;  // 5 cm above its resting place, lying
  config.object_model.pose = pose;
  mocks::MujocoSimulation world(config);
  const int steps = static_cast<int>(1.0 / world.stepSize());
  for (int i = 0; i < steps; ++i) world.step();
  const double radius = config.object_model.model->halfExtents().x();
  // MuJoCo's soft contact leaves a penetration of the order of g·(time constant)² (0.16 mm at 4 ms).
  const double sink = 9.81 * config.mujoco.contact_time_constant * config.mujoco.contact_time_constant * 2.0;
  CHECK(world.objectPose().translation().z() == Approx(*config.object.table_height + radius).margin(sink));
  CHECK(world.objectVelocity().norm() < 1e-3);
  // Still lying: its axis horizontal.
  CHECK(std::abs((world.objectPose().linear() * Vector3::UnitZ()).z()) < 1e-3);
  CHECK(world.handPartContacts().with_object == 0);
  CHECK(world.handPartContacts().with_table == 0);
}

TEST_CASE("MuJoCo: a finger pressed on a fixed sphere settles where K(θ − q) balances gravity and the contact", "[mocks][mujoco]") {
  mocks::WorldConfig config = mujocoConfig();
  config.object.friction = 1e-6;  // (almost) frictionless: the contact force is along the normal
  config.object.table_height.reset();
  config.wrist = Eigen::Isometry3d::Identity();
  const int finger = 2;  // middle
  const std::vector<double> q_touch = {0.0, 0.6, 0.5};
  online::FingerKinematics chain(config.hand.model.fingers[finger]);
  const Vector3 centre_in_tip = mocks::fingertipSphereCentre(config.hand, finger, config.hand_settings.contact_radius);
  const auto sphere_centre = [&] { return chain.point(4, centre_in_tip); };
  // The middle finger and a 2 cm sphere: the penalty test's index and 3 cm sphere reach the
  // thumb's links, which MuJoCo's hand has.
  const double radius = 0.02;
  const double contact_radius = config.hand_settings.contact_radius;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = testing::touchedSphereCentre(chain, centre_in_tip, q_touch, radius, contact_radius);
  config.object_model.model = planner::makeSphere(radius);
  config.object_model.pose = pose;
  mocks::MujocoSimulation world(config);
  world.setObjectFixed(true);
  std::vector<double> q0 = lowerPosture(config);
  for (int j = 0; j < 3; ++j) q0[static_cast<std::size_t>(3 * finger + j)] = q_touch[static_cast<std::size_t>(j)];
  world.setPosture(q0);
  std::vector<double> theta = q0;
  theta[3 * finger + 1] += 0.25;
  theta[3 * finger + 2] += 0.25;
  world.setMotorCommand(theta);
  for (int i = 0; i < static_cast<int>(2.0 / world.stepSize()); ++i) world.step();  // the motors arrive, the links settle
  const auto& q = world.jointPosition();
  std::vector<double> qf(q.begin() + 3 * finger, q.begin() + 3 * finger + 3);
  const mocks::ContactState& c = world.contacts()[finger];
  REQUIRE(c.touching);
  CHECK(world.handPartContacts().with_object == 0);  // the pad alone touches
  // The 1:1 coupling holds under the grasp's torque (a soft MuJoCo equality strayed 24 mrad).
  CHECK(world.couplingDeviation() < 1e-3);
  // The force MuJoCo reports on the fingertip (minus the force on the object), along the line
  // from the sphere's centre to the fingertip sphere's centre.
  (void)chain.update(qf);
  const Vector3 centre_offset = sphere_centre() - pose.translation();
  const Vector3 force_on_finger = -c.force_on_object;
  CAPTURE(force_on_finger.transpose(), centre_offset.normalized().transpose(), c.normal.transpose(), c.point.transpose());
  CHECK(force_on_finger.normalized().dot(centre_offset.normalized()) > 1.0 - 1e-6);
  CHECK(c.normal_force == Approx(force_on_finger.norm()).epsilon(1e-6));
  const auto statics = testing::fingerStatics(chain, centre_in_tip, qf, online::gravityInHand(Eigen::Quaterniond::Identity()));
  const Eigen::Matrix3d& jacobian = statics.jacobian;
  const Eigen::Vector3d& gravity_torque = statics.gravity_torque;
  // The contact acts at the contact point, not the sphere's centre: on a sphere the force passes
  // through both centres, so its moment about each joint is the same either way.
  const Eigen::Vector3d contact_torque = jacobian.transpose() * force_on_finger;
  for (int j = 0; j < 3; ++j) {
    const std::size_t i = static_cast<std::size_t>(3 * finger + j);
    const double spring = world.stiffness(static_cast<int>(i)) * (theta[i] - q[i]);
    INFO("joint " << j << ": K(θ−q) = " << spring << ", g = " << gravity_torque(j) << ", Jᵀf_finger = " << contact_torque(j));
    // At rest: K(θ − q) − g(q) + Jᵀ f_finger = 0. What MuJoCo adds to the chain (1 mg per
    // massless row, the coupling's 0.1 mrad) is below 1e-5 N·m; seen: 6e-6.
    CHECK(spring - gravity_torque(j) + contact_torque(j) == Approx(0.0).margin(1e-4));
  }
  CHECK(force_on_finger.norm() > 0.5);  // the spring really pressed
}

namespace {

// A 4 cm box pinched between two fingertip spheres along x, with the world's own contact
// settings (mjcfPhysics: the hand's and the object's classes, μ, condim 3, elliptic cones, the
// contact time constant), nothing else in the scene. Each sphere is on a slide joint along x
// pushed inward by a constant force `normal` N (a motor; its only freedom is along x, so gravity
// does not move it), so
// the normal force is `normal` whatever the penetration. Returns the box's drop after `seconds`;
// `slid`: a contact reached the cone's edge, |f_t| ≥ 0.99 μ f_n.
double mujocoPinchDrop(double normal, double seconds, bool& slid) {
  mocks::WorldConfig config = mujocoConfig();
  const double r = config.hand_settings.contact_radius, half = 0.02;
  const auto at = [](double x) { return std::to_string(x) + " 0 0"; };
  const std::string mjcf =
      "<mujoco>" + mocks::mjcfPhysics(config) +
      "<worldbody><body name=\"box\"><freejoint/><geom class=\"object\" type=\"box\" size=\"0.02 0.02 0.02\" mass=\"" +
      std::to_string(config.object.mass) + "\"/></body>"
      "<body name=\"a\" pos=\"" + at(half + r) + "\"><joint name=\"a\" type=\"slide\" axis=\"1 0 0\"/>"
      "<geom class=\"hand\" type=\"sphere\" size=\"" + std::to_string(r) + "\" mass=\"0.01\"/></body>"
      "<body name=\"b\" pos=\"" + at(-half - r) + "\"><joint name=\"b\" type=\"slide\" axis=\"1 0 0\"/>"
      "<geom class=\"hand\" type=\"sphere\" size=\"" + std::to_string(r) + "\" mass=\"0.01\"/></body></worldbody>"
      "<actuator><motor joint=\"a\" gear=\"-1\"/><motor joint=\"b\" gear=\"1\"/></actuator></mujoco>";
  mjModel* model = mocks::compileMjcf(mjcf);
  mjData* data = mj_makeData(model);
  data->ctrl[0] = data->ctrl[1] = normal;
  slid = false;
  for (int i = 0; i < static_cast<int>(seconds / model->opt.timestep); ++i) {
    mj_step(model, data);
    for (int k = 0; k < data->ncon; ++k) {
      mjtNum f[6];
      mj_contactForce(model, data, k, f);
      slid = slid || (f[0] > 0.1 * normal && std::hypot(f[1], f[2]) >= 0.99 * config.object.friction * f[0]);
    }
  }
  const double z = data->qpos[2];
  mj_deleteData(data);
  mj_deleteModel(model);
  return z;
}

}  // namespace

TEST_CASE("MuJoCo: a pinch with too little normal force slides at g − 2μf_n/m, with enough it holds", "[mocks][mujoco]") {
  const double mu = 0.3, m = 0.1, g = 9.81;
  SECTION("2μf_n < mg: slides down at a = g − 2μf_n/m") {
    const double normal = 0.6;  // friction holds at most 0.36 N of 0.98 N
    bool slid = false;
    const double t = 0.1;
    const double drop = mujocoPinchDrop(normal, t, slid);
    CHECK(slid);
    CHECK(drop == Approx(-0.5 * (g - 2 * mu * normal / m) * t * t).epsilon(0.05));
  }
  SECTION("2μf_n > mg: holds") {
    const double normal = 3.6;  // friction can hold 2.16 N
    bool slid = false;
    const double drop = mujocoPinchDrop(normal, 0.5, slid);
    CHECK_FALSE(slid);
    // MuJoCo's friction is a soft constraint too: it creeps by at most the order of g·t_c².
    CHECK(drop > -1e-3);
  }
}

TEST_CASE("The world file's engine and MuJoCo settings are refused by name when they cannot be used", "[mocks][config]") {
  const std::string base = std::string(GRASPD_SOURCE_DIR) + "/config/sim";
  const config::Json file = config::readDocumentFile(base + "/mock_world.yaml");
  CHECK(mocks::parseWorldConfig(file, base).engine == mocks::PhysicsEngine::Penalty);  // as the file says
  config::Json doc = file;
  doc["physics"]["engine"] = "mujoco";
  const mocks::WorldConfig mujoco = mocks::parseWorldConfig(doc, base);
  CHECK(mujoco.engine == mocks::PhysicsEngine::Mujoco);
  CHECK(mujoco.mujoco.rate == 2000.0);
  struct Bad {
    const char* key;
    config::Json value;
    const char* named;
  };
  const Bad cases[] = {
      {"engine", "bullet", "physics.engine"},
      {"mujoco.rate_hz", 1500.0, "physics.mujoco.rate_hz"},  // not a multiple of the 1 kHz tick
      {"mujoco.rate_hz", 50000.0, "physics.mujoco.rate_hz"},
      {"mujoco.contact_time_constant", 0.0005, "physics.mujoco.contact_time_constant"},  // one step at 2 kHz
      {"mujoco.impratio", -1.0, "physics.mujoco.impratio"},
      {"mujoco.noslip_iterations", -3, "physics.mujoco.noslip_iterations"},
      {"mujoco.solver", "CG", "solver"},  // an unknown key
  };
  for (const Bad& b : cases) {
    config::Json d = doc;
    const std::string key = b.key;
    if (key.rfind("mujoco.", 0) == 0) d["physics"]["mujoco"][key.substr(7)] = b.value;
    else d["physics"][key] = b.value;
    CAPTURE(key, b.value.dump());
    CHECK_THROWS_WITH(mocks::parseWorldConfig(d, base), Catch::Contains(b.named));
  }
}
