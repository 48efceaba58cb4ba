// The scene in MuJoCo (see the header).
#include "mocks/mujoco_simulation.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <mujoco/mujoco.h>

#include "mocks/mjcf_model.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::mocks {

namespace {

// MuJoCo's defaults write MUJOCO_LOG.TXT into the working directory, and exit() on an error:
// mock_world says it on stderr instead, and an error (MuJoCo's own bug or memory) aborts.
void onMujocoWarning(const char* text) { std::fprintf(stderr, "mock_world: MuJoCo warning: %s\n", text); }
void onMujocoError(const char* text) {
  std::fprintf(stderr, "mock_world: MuJoCo error: %s\n", text);
  std::abort();
}

}  // namespace

mjModel* compileMjcf(const std::string& mjcf) {
  static std::once_flag handlers;
  std::call_once(handlers, [] {
    mju_user_warning = onMujocoWarning;
    mju_user_error = onMujocoError;
  });
  auto vfs = std::make_unique<mjVFS>();  // 2 MB of file names: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "mock_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0)
    throw online::InvalidInput("physics.engine", "MuJoCo: no room for the model in its virtual file system");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw online::InvalidInput("physics.engine", std::string("MuJoCo refused the generated model: ") + error);
  return model;
}

namespace {

int idOf(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw online::InvalidInput("physics.engine", "the generated model has no '" + name + "'");
  return id;
}

}  // namespace

MujocoSimulation::MujocoSimulation(const WorldConfig& config)
    : model_(compileMjcf(mjcfFromWorld(config))),
      arm_(config.wrist),
      tactile_(*config.hand.fingertip_cloud, config.tactile),
      friction_(config.object.friction),
      motor_speed_(config.hand_settings.motor_speed) {
  data_ = mj_makeData(model_);
  findIndices(config);
  for (const Joint& j : joints_) q_.push_back(j.lower);
  setPosture(q_);
  contacts_.assign(fingers_.size(), ContactState{});
}

MujocoSimulation::~MujocoSimulation() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void MujocoSimulation::findIndices(const WorldConfig& config) {
  const auto& hand = config.hand.model;
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const std::string& name = hand.finger_names[static_cast<std::size_t>(f)];
    const auto& finger = hand.fingers[static_cast<std::size_t>(f)];
    const std::size_t first = joints_.size();
    for (int j = 0; j < finger.actuated_count; ++j) {
      const auto& jc = config.hand.joints[static_cast<std::size_t>(j)];
      const int id = idOf(model_, mjOBJ_JOINT, mjcfJointName(name, jc.name));
      Joint joint;
      joint.qpos = model_->jnt_qposadr[id];
      joint.dof = model_->jnt_dofadr[id];
      joint.actuator = idOf(model_, mjOBJ_ACTUATOR, mjcfJointName(name, jc.name));
      joint.stiffness = jc.stiffness;
      joint.lower = hand.lower[static_cast<std::size_t>(f)](j);
      joint.upper = hand.upper[static_cast<std::size_t>(f)](j);
      joints_.push_back(joint);
    }
    bool own_seen[8] = {};
    for (int i = 0; i < static_cast<int>(finger.rows.size()); ++i) {
      const auto& r = finger.rows[static_cast<std::size_t>(i)];
      if (r.source < 0) continue;
      if (!own_seen[r.source]) {
        own_seen[r.source] = true;
        continue;
      }
      const int id = idOf(model_, mjOBJ_JOINT, mjcfRowName(name, i));
      joints_[first + static_cast<std::size_t>(r.source)].coupled.emplace_back(model_->jnt_qposadr[id], r.ratio);
    }
    Finger fi;
    fi.tip_geom = idOf(model_, mjOBJ_GEOM, mjcfTipName(name));
    fi.tip_body = idOf(model_, mjOBJ_BODY, mjcfRowName(name, static_cast<int>(finger.rows.size()) - 1));
    fingers_.push_back(fi);
  }
  object_body_ = idOf(model_, mjOBJ_BODY, "object");
  object_geom_ = idOf(model_, mjOBJ_GEOM, "object");
  const int free = idOf(model_, mjOBJ_JOINT, "object");
  object_qpos_ = model_->jnt_qposadr[free];
  object_dof_ = model_->jnt_dofadr[free];
  wrist_mocap_ = model_->body_mocapid[idOf(model_, mjOBJ_BODY, "wrist")];
  table_geom_ = config.object.table_height ? idOf(model_, mjOBJ_GEOM, "table") : -1;
}

double MujocoSimulation::time() const { return data_->time; }
double MujocoSimulation::stepSize() const { return model_->opt.timestep; }

void MujocoSimulation::setJoint(const Joint& j, double q) {
  data_->qpos[j.qpos] = q;
  data_->qvel[j.dof] = 0.0;
  for (const auto& [qpos, ratio] : j.coupled) data_->qpos[qpos] = ratio * q;
}

void MujocoSimulation::setMotorCommand(std::span<const double> theta) {
  for (std::size_t i = 0; i < command_.size() && i < theta.size(); ++i)
    command_[i] = std::clamp(theta[i], joints_[i].lower, joints_[i].upper);
}

void MujocoSimulation::setPosture(std::span<const double> q) {
  q_.resize(joints_.size());
  theta_.resize(joints_.size());
  command_.resize(joints_.size());
  for (std::size_t i = 0; i < joints_.size() && i < q.size(); ++i) {
    q_[i] = theta_[i] = command_[i] = std::clamp(q[i], joints_[i].lower, joints_[i].upper);
    setJoint(joints_[i], q_[i]);
    joints_[i].frozen_at = q_[i];
  }
  const Eigen::Isometry3d& wrist = arm_.pose();
  const Eigen::Quaterniond r(wrist.linear());
  for (int k = 0; k < 3; ++k) data_->mocap_pos[3 * wrist_mocap_ + k] = wrist.translation()[k];
  const double quat[4] = {r.w(), r.x(), r.y(), r.z()};
  std::copy_n(quat, 4, data_->mocap_quat + 4 * wrist_mocap_);
  mj_forward(model_, data_);
}

void MujocoSimulation::setFrozen(int joint, bool frozen) {
  if (joint < 0 || joint >= jointCount()) return;
  Joint& j = joints_[static_cast<std::size_t>(joint)];
  if (frozen && !j.frozen) j.frozen_at = data_->qpos[j.qpos];
  j.frozen = frozen;
}

void MujocoSimulation::setLoad(int joint, double torque) {
  if (joint >= 0 && joint < jointCount()) joints_[static_cast<std::size_t>(joint)].load = torque;
}

std::vector<double> MujocoSimulation::jointTorque() const {
  std::vector<double> tau(q_.size());
  for (std::size_t i = 0; i < q_.size(); ++i) tau[i] = joints_[i].stiffness * (theta_[i] - q_[i]);
  return tau;
}

Eigen::Isometry3d MujocoSimulation::objectPose() const {
  const mjtNum* p = data_->qpos + object_qpos_;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vector3(p[0], p[1], p[2]);
  pose.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  return pose;
}

Vector3 MujocoSimulation::objectVelocity() const {
  const mjtNum* v = data_->qvel + object_dof_;  // a free joint's linear velocity is in {W}
  return Vector3(v[0], v[1], v[2]);
}

void MujocoSimulation::placeObject(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond r(pose.linear());
  const double qpos[7] = {pose.translation().x(), pose.translation().y(), pose.translation().z(), r.w(), r.x(), r.y(), r.z()};
  std::copy_n(qpos, 7, data_->qpos + object_qpos_);
  std::fill_n(data_->qvel + object_dof_, 6, 0.0);
  if (object_fixed_) object_fixed_at_.assign(qpos, qpos + 7);
  mj_forward(model_, data_);
}

void MujocoSimulation::setObjectFixed(bool fixed) {
  object_fixed_ = fixed;
  if (fixed) object_fixed_at_.assign(data_->qpos + object_qpos_, data_->qpos + object_qpos_ + 7);
}

void MujocoSimulation::step() {
  const double dt = stepSize();
  arm_.step(dt);
  const Eigen::Isometry3d& wrist = arm_.pose();
  const Eigen::Quaterniond r(wrist.linear());
  for (int k = 0; k < 3; ++k) data_->mocap_pos[3 * wrist_mocap_ + k] = wrist.translation()[k];
  const double quat[4] = {r.w(), r.x(), r.y(), r.z()};
  std::copy_n(quat, 4, data_->mocap_quat + 4 * wrist_mocap_);
  const double max_motor_step = motor_speed_ * dt;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    theta_[i] += std::clamp(command_[i] - theta_[i], -max_motor_step, max_motor_step);
    data_->ctrl[joints_[i].actuator] = theta_[i];
    data_->qfrc_applied[joints_[i].dof] = joints_[i].load;
  }
  mjtNum* wrench = data_->xfrc_applied + 6 * object_body_;
  std::fill_n(wrench, 6, 0.0);
  if (push_.remaining > 0.0) {
    for (int k = 0; k < 3; ++k) {
      wrench[k] = push_.force[k];
      wrench[3 + k] = push_.torque[k];
    }
    push_.remaining -= dt;
  }
  mj_step(model_, data_);
  // Fault injection and fixtures: what must not move is put back, at rest.
  for (const Joint& j : joints_)
    if (j.frozen) setJoint(j, j.frozen_at);
  if (object_fixed_) {
    std::copy(object_fixed_at_.begin(), object_fixed_at_.end(), data_->qpos + object_qpos_);
    std::fill_n(data_->qvel + object_dof_, 6, 0.0);
  }
  readJoints();
  readContacts();
}

void MujocoSimulation::readJoints() {
  for (std::size_t i = 0; i < joints_.size(); ++i) q_[i] = data_->qpos[joints_[i].qpos];
}

void MujocoSimulation::readContacts() {
  for (ContactState& c : contacts_) c = ContactState{};
  part_contacts_ = {};
  const Eigen::Isometry3d object_from_world = objectPose().inverse();
  for (int k = 0; k < data_->ncon; ++k) {
    const mjContact& con = data_->contact[k];
    const bool object_first = con.geom1 == object_geom_;
    if (!object_first && con.geom2 != object_geom_) {
      if (con.geom1 == table_geom_ || con.geom2 == table_geom_) ++part_contacts_.with_table;  // the hand on the table
      continue;
    }
    const int other = object_first ? con.geom2 : con.geom1;
    if (other == table_geom_) continue;  // the object on the table
    const auto finger = std::find_if(fingers_.begin(), fingers_.end(), [&](const Finger& f) { return f.tip_geom == other; });
    if (finger == fingers_.end()) {
      ++part_contacts_.with_object;
      continue;
    }
    ContactState& c = contacts_[static_cast<std::size_t>(finger - fingers_.begin())];
    mjtNum local[6];
    mj_contactForce(model_, data_, k, local);
    // The frame's rows are the normal (from geom1 to geom2) and two tangents; the force is
    // what geom1 exerts on geom2.
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(con.frame);
    const Vector3 on_geom2 = frame.transpose() * Vector3(local[0], local[1], local[2]);
    const Vector3 on_object = object_first ? Vector3(-on_geom2) : on_geom2;
    const Vector3 outward = object_first ? Vector3(frame.row(0).transpose()) : Vector3(-frame.row(0).transpose());
    const double tangential = std::hypot(local[1], local[2]);
    c.point = (c.normal_force * c.point + local[0] * Vector3(con.pos[0], con.pos[1], con.pos[2])) /
              std::max(c.normal_force + local[0], 1e-12);
    c.normal_force += local[0];
    c.force_on_object += on_object;
    c.normal = outward;
    c.penetration = std::max(c.penetration, -con.dist);
    c.touching = c.normal_force > 0.0 || c.touching;
    c.sliding = c.sliding || tangential >= 0.99 * friction_ * local[0];
    c.anchor_in_object = object_from_world * c.point;  // where on the object it touches
  }
}

double MujocoSimulation::couplingDeviation() const {
  double worst = 0.0;
  for (const Joint& j : joints_)
    for (const auto& [qpos, ratio] : j.coupled) worst = std::max(worst, std::abs(data_->qpos[qpos] - ratio * data_->qpos[j.qpos]));
  return worst;
}

Eigen::Isometry3d MujocoSimulation::fingertipFrame(int f) const {
  const int body = fingers_[static_cast<std::size_t>(f)].tip_body;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vector3(data_->xpos[3 * body], data_->xpos[3 * body + 1], data_->xpos[3 * body + 2]);
  t.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * body);
  return t;
}

const std::vector<std::uint8_t>& MujocoSimulation::renderTactile() {
  tactile_.beginFrame();
  for (int f = 0; f < fingerCount(); ++f) {
    const ContactState& c = contacts_[static_cast<std::size_t>(f)];
    if (c.touching) tactile_.addContact(f, fingertipFrame(f).inverse() * c.point, c.normal_force);
  }
  tactile_.endFrame();
  return tactile_.sensels();
}

}  // namespace graspd::mocks
