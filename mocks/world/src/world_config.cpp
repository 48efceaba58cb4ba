// WorldConfig from YAML (see the header).
#include "mocks/world_config.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "config/document_file.hpp"
#include "config/json_fields.hpp"
#include "planner_online/invalid_input.hpp"
#include "transport/link_settings.hpp"

namespace graspd::mocks {
namespace {

using config::Json;
using config::fieldPath;
using config::readNumber;

Eigen::Isometry3d readPose(const Json& value, const std::string& path) {
  config::requireObject(value, path);
  config::rejectUnknownKeys(value, path, {"position", "orientation"});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = config::readVector3(value.at("position"), fieldPath(path, "position"));
  if (value.contains("orientation")) {
    const Json& q = config::requireArray(value.at("orientation"), fieldPath(path, "orientation"));
    if (q.size() != 4) throw online::InvalidInput(fieldPath(path, "orientation"), "a quaternion [w, x, y, z]");
    Eigen::Quaterniond quaternion(readNumber(q[0], path + ".orientation[0]"), readNumber(q[1], path + ".orientation[1]"),
                                  readNumber(q[2], path + ".orientation[2]"), readNumber(q[3], path + ".orientation[3]"));
    if (quaternion.norm() < 1e-9) throw online::InvalidInput(fieldPath(path, "orientation"), "a non-zero quaternion");
    pose.linear() = quaternion.normalized().toRotationMatrix();
  }
  return pose;
}

double positive(const Json& parent, const char* key, double fallback, const std::string& path) {
  if (!parent.contains(key)) return fallback;
  const double v = readNumber(parent.at(key), fieldPath(path, key));
  if (!(v > 0.0)) throw online::InvalidInput(fieldPath(path, key), "a number > 0");
  return v;
}

void readMujoco(const Json& m, WorldConfig& c) {
  const std::string path = "physics.mujoco";
  config::requireObject(m, path);
  config::rejectUnknownKeys(m, path, {"rate_hz", "contact_time_constant", "contact_damping_ratio", "link_armature", "impratio", "noslip_iterations"});
  auto& s = c.mujoco;
  s.rate = positive(m, "rate_hz", s.rate, path);
  const double per_tick = s.rate / 1000.0;
  if (std::abs(per_tick - std::round(per_tick)) > 1e-9 || per_tick < 1.0 || per_tick > 20.0)
    throw online::InvalidInput("physics.mujoco.rate_hz", "a multiple of the world's 1 kHz tick, 1000 … 20000 Hz");
  s.contact_time_constant = positive(m, "contact_time_constant", s.contact_time_constant, path);
  s.contact_damping_ratio = positive(m, "contact_damping_ratio", s.contact_damping_ratio, path);
  s.link_armature = positive(m, "link_armature", s.link_armature, path);
  s.impratio = positive(m, "impratio", s.impratio, path);
  if (m.contains("noslip_iterations")) s.noslip_iterations = config::readInteger(m.at("noslip_iterations"), "physics.mujoco.noslip_iterations");
  if (s.noslip_iterations < 0 || s.noslip_iterations > 1000) throw online::InvalidInput("physics.mujoco.noslip_iterations", "0 … 1000");
}

void readPhysics(const Json& p, WorldConfig& c) {
  const std::string path = "physics";
  config::requireObject(p, path);
  config::rejectUnknownKeys(p, path, {"engine", "normal_stiffness", "normal_damping", "tangential_stiffness", "tangential_damping",
                                      "link_damping", "motor_speed", "contact_radius", "mujoco"});
  if (p.contains("engine")) {
    const std::string engine = config::readString(p.at("engine"), "physics.engine");
    if (engine == "penalty") c.engine = PhysicsEngine::Penalty;
    else if (engine == "mujoco") c.engine = PhysicsEngine::Mujoco;
    else throw online::InvalidInput("physics.engine", "'penalty' or 'mujoco', not '" + engine + "'");
  }
  if (p.contains("mujoco")) readMujoco(p.at("mujoco"), c);
  auto& law = c.object.law;
  law.normal_stiffness = positive(p, "normal_stiffness", law.normal_stiffness, path);
  law.normal_damping = positive(p, "normal_damping", law.normal_damping, path);
  law.tangential_stiffness = positive(p, "tangential_stiffness", law.tangential_stiffness, path);
  law.tangential_damping = positive(p, "tangential_damping", law.tangential_damping, path);
  c.hand_settings.link_damping = positive(p, "link_damping", c.hand_settings.link_damping, path);
  c.hand_settings.motor_speed = positive(p, "motor_speed", c.hand_settings.motor_speed, path);
  c.hand_settings.contact_radius = positive(p, "contact_radius", c.hand_settings.contact_radius, path);
}

void readTactile(const Json& t, WorldConfig& c) {
  const std::string path = "tactile";
  config::requireObject(t, path);
  config::rejectUnknownKeys(t, path, {"rows", "cols", "regions", "counts_per_newton", "spread", "noise", "seed"});
  auto& s = c.tactile;
  if (t.contains("rows")) s.rows = config::readInteger(t.at("rows"), "tactile.rows");
  if (t.contains("cols")) s.cols = config::readInteger(t.at("cols"), "tactile.cols");
  if (s.rows < 4 || s.rows > 64 || s.cols < 4 || s.cols > 64) throw online::InvalidInput("tactile.rows/cols", "4..64 each");
  s.counts_per_newton = positive(t, "counts_per_newton", s.counts_per_newton, path);
  s.spread = positive(t, "spread", s.spread, path);
  if (t.contains("noise")) s.noise = readNumber(t.at("noise"), "tactile.noise");
  if (s.noise < 0.0) throw online::InvalidInput("tactile.noise", "a standard deviation ≥ 0");
  if (t.contains("seed")) s.seed = static_cast<std::uint32_t>(config::readInteger(t.at("seed"), "tactile.seed"));
  const std::string regions = config::readString(t.at("regions"), "tactile.regions");
  s.regions.clear();
  std::size_t start = 0;
  while (start < regions.size()) {
    const std::size_t end = std::min(regions.find(';', start), regions.size());
    wire::tactile::FingertipRegion r;
    if (std::sscanf(regions.substr(start, end - start).c_str(), "%d,%d", &r.row0, &r.col0) != 2 || r.row0 < 0 ||
        r.col0 < 0 || r.row0 + 4 > s.rows || r.col0 + 4 > s.cols)
      throw online::InvalidInput("tactile.regions", "'row,col;…' with each 4 × 4 region inside the sheet");
    s.regions.push_back(r);
    start = end + 1;
  }
}

}  // namespace

std::string_view toString(PhysicsEngine engine) {
  return engine == PhysicsEngine::Mujoco ? "mujoco" : "penalty";
}

WorldConfig parseWorldConfig(const Json& d, const std::string& base_dir) {
  config::requireObject(d, "mock world");
  config::rejectUnknownKeys(d, "", {"description", "hand", "object", "table_height", "wrist", "endpoints", "rates_hz",
                                    "physics", "tactile", "faults", "priority"});
  WorldConfig c;
  const std::string hand_path = config::readString(d.at("hand"), "hand");
  c.hand = config::loadHandConfig((std::filesystem::path(base_dir) / hand_path).string());
  if (!c.hand.fingertip_cloud) throw online::InvalidInput("hand", "a hand file with a fingertip_cloud (the tactile mapping)");

  const Json& object = config::requireObject(d.at("object"), "object");
  Json shape_part = Json::object();
  for (const char* key : {"shape", "dimensions", "pose"})
    if (object.contains(key)) shape_part[key] = object.at(key);
  config::rejectUnknownKeys(object, "object", {"shape", "dimensions", "pose", "mass", "friction", "rolling_resistance"});
  c.object_model = config::parseObjectRequest(shape_part);
  c.object.mass = positive(object, "mass", c.object.mass, "object");
  c.object.friction = positive(object, "friction", c.object.friction, "object");
  if (object.contains("rolling_resistance")) {
    c.object.rolling_resistance = readNumber(object.at("rolling_resistance"), "object.rolling_resistance");
    if (!(c.object.rolling_resistance >= 0.0 && c.object.rolling_resistance <= 1.0))
      throw online::InvalidInput("object.rolling_resistance", "expected a coefficient in [0, 1]");
  }
  if (d.contains("table_height")) c.object.table_height = readNumber(d.at("table_height"), "table_height");
  if (d.contains("wrist")) c.wrist = readPose(d.at("wrist"), "wrist");
  if (d.contains("priority")) {
    c.priority = config::readInteger(d.at("priority"), "priority");
    if (c.priority < 0 || c.priority > 98) throw online::InvalidInput("priority", "0 (an ordinary thread) … 98");
  }

  if (d.contains("endpoints")) {
    const Json& e = config::requireObject(d.at("endpoints"), "endpoints");
    config::rejectUnknownKeys(e, "endpoints", {"hand", "arm", "tactile", "control"});
    if (e.contains("hand")) c.endpoints.hand = config::readString(e.at("hand"), "endpoints.hand");
    for (auto [key, target] : {std::pair{"arm", &c.endpoints.arm}, {"tactile", &c.endpoints.tactile}, {"control", &c.endpoints.control}})
      if (e.contains(key)) {
        *target = config::readString(e.at(key), fieldPath("endpoints", key));
        try {
          (void)transport::parseHostPort(*target, true);
        } catch (const std::invalid_argument& error) {
          throw online::InvalidInput(fieldPath("endpoints", key), error.what());
        }
      }
  }
  if (d.contains("rates_hz")) {
    const Json& r = config::requireObject(d.at("rates_hz"), "rates_hz");
    config::rejectUnknownKeys(r, "rates_hz", {"physics", "hand_status", "tactile", "arm_state"});
    c.rates.physics = positive(r, "physics", c.rates.physics, "rates_hz");
    c.rates.hand_status = positive(r, "hand_status", c.rates.hand_status, "rates_hz");
    c.rates.tactile = positive(r, "tactile", c.rates.tactile, "rates_hz");
    c.rates.arm_state = positive(r, "arm_state", c.rates.arm_state, "rates_hz");
    if (c.rates.physics < 1000.0) throw online::InvalidInput("rates_hz.physics", "≥ 1000 Hz (the hand's springs need it)");
  }
  if (d.contains("physics")) readPhysics(d.at("physics"), c);
  if (c.mujoco.contact_time_constant < 2.0 / c.mujoco.rate)
    throw online::InvalidInput("physics.mujoco.contact_time_constant", "at least two MuJoCo steps (2 / physics.mujoco.rate_hz s)");
  if (!d.contains("tactile")) throw online::InvalidInput("tactile", "the sheet and its fingertip regions");
  readTactile(d.at("tactile"), c);
  if (static_cast<int>(c.tactile.regions.size()) != c.hand.model.fingerCount())
    throw online::InvalidInput("tactile.regions", "one region per finger of the hand");
  if (d.contains("faults"))
    for (const Json& f : config::requireArray(d.at("faults"), "faults")) c.faults.push_back(config::readString(f, "faults[]"));
  return c;
}

WorldConfig loadWorldConfig(const std::string& path) {
  const Json document = config::readDocumentFile(path);
  try {
    return parseWorldConfig(document, std::filesystem::path(path).parent_path().string());
  } catch (const online::InvalidInput& e) {
    throw online::InvalidInput(path, e.what());
  }
}

}  // namespace graspd::mocks
