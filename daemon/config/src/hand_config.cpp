// Hand and fingertip configuration files.
#include "config/hand_config.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "config/document_file.hpp"
#include "config/json_fields.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::config {

using online::InvalidInput;

namespace {

const Json& field(const Json& object, const char* key, const std::string& path) {
  if (!object.contains(key)) throw InvalidInput(fieldPath(path, key), "is required");
  return object[key];
}

Eigen::Isometry3d readTransform(const Json& value, const std::string& path) {
  requireArray(value, path);
  if (value.size() != 3)
    throw InvalidInput(path, "must be the top 3 rows [R | t] of a homogeneous transform");
  Eigen::Matrix<double, 3, 4> m;
  for (int r = 0; r < 3; ++r) {
    const Json& row = value[r];
    if (!row.is_array() || row.size() != 4) throw InvalidInput(path, "every row needs 4 numbers");
    for (int c = 0; c < 4; ++c) m(r, c) = readNumber(row[c], path);
  }
  const Eigen::Matrix3d rot = m.leftCols<3>();
  // The appendix values carry 6 digits: accept them as a rotation to that precision, then
  // re-orthonormalise so the kinematics stay rigid.
  if ((rot.transpose() * rot - Eigen::Matrix3d::Identity()).norm() > 1e-4 ||
      rot.determinant() < 0) {
    throw InvalidInput(path, "rotation part is not a rotation matrix");
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(rot).normalized().toRotationMatrix();
  t.translation() = m.col(3);
  return t;
}

double readLength(const Json& entry, const char* key, const std::string& p) {
  const std::string path = p + "." + key;
  const double c = readNumber(field(entry, key, p), path);
  if (!(std::isfinite(c) && c >= 0.0)) throw InvalidInput(path, "must be a finite length ≥ 0 (m)");
  return c;
}

// The `row` of an entry attached to a frame of the chain (link masses, link capsules).
int readDhRow(const Json& entry, const std::string& p, const online::FingerModel& chain) {
  const int row = readInteger(field(entry, "row", p), p + ".row");
  if (row < 0 || row >= static_cast<int>(chain.rows.size()))
    throw InvalidInput(p + ".row", "must index a DH row");
  return row;
}

std::vector<online::LinkMass> readLinkMasses(const Json& value, const online::FingerModel& chain) {
  const Json& masses = requireArray(value, "link_masses");
  std::vector<online::LinkMass> out;
  for (std::size_t k = 0; k < masses.size(); ++k) {
    const std::string p = "link_masses[" + std::to_string(k) + "]";
    const Json& m = requireObject(masses[k], p);
    rejectUnknownKeys(m, p, {"row", "mass", "center"});
    online::LinkMass link;
    link.row = readDhRow(m, p, chain);
    link.mass = readNumber(field(m, "mass", p), p + ".mass");
    link.center = readVector3(field(m, "center", p), p + ".center");
    if (link.mass < 0.0) throw InvalidInput(p + ".mass", "must be ≥ 0 (kg)");
    out.push_back(link);
  }
  return out;
}

std::vector<online::LinkCapsule> readLinkCapsules(const Json& value,
                                                  const online::FingerModel& chain) {
  const Json& capsules = requireArray(value, "link_capsules");
  std::vector<online::LinkCapsule> out;
  for (std::size_t k = 0; k < capsules.size(); ++k) {
    const std::string p = "link_capsules[" + std::to_string(k) + "]";
    const Json& e = requireObject(capsules[k], p);
    rejectUnknownKeys(e, p, {"row", "from", "to", "radius"});
    online::LinkCapsule c;
    c.row = readDhRow(e, p, chain);
    c.from = readVector3(field(e, "from", p), p + ".from");
    c.to = readVector3(field(e, "to", p), p + ".to");
    c.radius = readLength(e, "radius", p);
    out.push_back(c);
  }
  return out;
}

std::vector<online::PalmPlate> readPalmPlates(const Json& value) {
  const Json& plates = requireArray(value, "palm_plates");
  std::vector<online::PalmPlate> out;
  for (std::size_t k = 0; k < plates.size(); ++k) {
    const std::string p = "palm_plates[" + std::to_string(k) + "]";
    const Json& e = requireObject(plates[k], p);
    rejectUnknownKeys(e, p, {"corners", "half_thickness"});
    online::PalmPlate plate;
    const Json& corners = requireArray(field(e, "corners", p), p + ".corners");
    for (std::size_t c = 0; c < corners.size(); ++c)
      plate.corners.push_back(readVector3(corners[c], p + ".corners[" + std::to_string(c) + "]"));
    plate.half_thickness = readLength(e, "half_thickness", p);
    out.push_back(plate);
  }
  return out;
}

// Needs the finger names, so it runs after the fingers are read.
void readAbduction(const Json& value, online::HandModel& hand) {
  const Json& a = requireObject(value, "abduction");
  rejectUnknownKeys(a, "abduction", {"joint", "order"});
  hand.abduction_joint = readInteger(field(a, "joint", "abduction"), "abduction.joint");
  const Json& order = requireArray(field(a, "order", "abduction"), "abduction.order");
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::string p = "abduction.order[" + std::to_string(k) + "]";
    const std::string name = readString(order[k], p);
    const int f = hand.fingerIndex(name);
    if (f < 0) throw InvalidInput(p, "\"" + name + "\" is not one of the hand's fingers");
    hand.abduction_order.push_back(f);
  }
}

// `sensors`: torque_range (N·m), tracking {motor_error_deg, link_error_deg, time_s}.
HandSensorConfig readSensors(const Json& value) {
  requireObject(value, "sensors");
  rejectUnknownKeys(value, "sensors", {"torque_range", "tracking"});
  HandSensorConfig c;
  auto positive = [](const Json& v, const std::string& p) {
    const double x = readNumber(v, p);
    if (!(x > 0.0)) throw InvalidInput(p, "must be > 0");
    return x;
  };
  if (value.contains("torque_range")) c.torque_range = positive(value["torque_range"], "sensors.torque_range");
  if (value.contains("tracking")) {
    const Json& t = requireObject(value["tracking"], "sensors.tracking");
    rejectUnknownKeys(t, "sensors.tracking", {"motor_error_deg", "link_error_deg", "time_s"});
    if (t.contains("motor_error_deg")) c.motor_tracking_error = positive(t["motor_error_deg"], "sensors.tracking.motor_error_deg") * online::kRadiansPerDegree;
    if (t.contains("link_error_deg")) c.link_tracking_error = positive(t["link_error_deg"], "sensors.tracking.link_error_deg") * online::kRadiansPerDegree;
    if (t.contains("time_s")) c.tracking_time = positive(t["time_s"], "sensors.tracking.time_s");
  }
  return c;
}

}  // namespace

HandConfig loadHandConfig(const std::string& path) {
  const Json doc = readDocumentFile(path);
  requireObject(doc, path);
  rejectUnknownKeys(doc, "",
                    {"description", "units", "dh_rows", "joints", "link_masses", "tip",
                     "fingertip_cloud", "link_capsules", "palm_plates", "abduction", "fingers", "sensors"});
  online::FingerModel chain;
  const Json& rows = requireArray(field(doc, "dh_rows", ""), "dh_rows");
  int actuated = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string p = "dh_rows[" + std::to_string(i) + "]";
    const Json& r = requireObject(rows[i], p);
    rejectUnknownKeys(r, p, {"alpha", "a", "theta", "d", "joint", "ratio"});
    online::DhRow row;
    row.alpha = readNumber(field(r, "alpha", p), p + ".alpha");
    row.a = readNumber(field(r, "a", p), p + ".a");
    row.theta = readNumber(field(r, "theta", p), p + ".theta");
    row.d = readNumber(field(r, "d", p), p + ".d");
    if (r.contains("joint")) row.source = readInteger(r["joint"], p + ".joint");
    if (r.contains("ratio")) row.ratio = readNumber(r["ratio"], p + ".ratio");
    actuated = std::max(actuated, row.source + 1);
    chain.rows.push_back(row);
  }
  if (chain.rows.empty() || chain.rows.size() > online::FingerKinematics::kMaxRows) {
    throw InvalidInput("dh_rows", "needs 1 to 8 rows");
  }
  HandConfig hand;
  const Json& joints = requireArray(field(doc, "joints", ""), "joints");
  if (static_cast<int>(joints.size()) != actuated ||
      actuated > online::FingerKinematics::kMaxActuated) {
    throw InvalidInput("joints", "needs one entry per actuated joint the DH rows use (" +
                                     std::to_string(actuated) + ", at most 4)");
  }
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const std::string p = "joints[" + std::to_string(k) + "]";
    const Json& j = requireObject(joints[k], p);
    rejectUnknownKeys(j, p, {"name", "lower_deg", "upper_deg", "stiffness", "torque_limit"});
    JointConfig jc;
    jc.name = readString(field(j, "name", p), p + ".name");
    jc.lower = readNumber(field(j, "lower_deg", p), p + ".lower_deg") * std::numbers::pi / 180.0;
    jc.upper = readNumber(field(j, "upper_deg", p), p + ".upper_deg") * std::numbers::pi / 180.0;
    jc.stiffness = readNumber(field(j, "stiffness", p), p + ".stiffness");
    jc.torque_limit = readNumber(field(j, "torque_limit", p), p + ".torque_limit");
    if (!(jc.lower < jc.upper)) throw InvalidInput(p + ".lower_deg", "must be below upper_deg");
    if (!(jc.stiffness > 0.0)) throw InvalidInput(p + ".stiffness", "must be > 0 (N·m/rad)");
    if (!(jc.torque_limit > 0.0)) throw InvalidInput(p + ".torque_limit", "must be > 0 (N·m)");
    hand.joints.push_back(jc);
  }
  chain.actuated_count = actuated;
  if (doc.contains("link_masses")) chain.masses = readLinkMasses(doc["link_masses"], chain);
  if (doc.contains("tip")) chain.tip = readVector3(doc["tip"], "tip");
  Eigen::VectorXd lower(actuated), upper(actuated);
  for (int k = 0; k < actuated; ++k) {
    lower[k] = hand.joints[k].lower;
    upper[k] = hand.joints[k].upper;
  }
  const std::vector<online::LinkCapsule> link_capsules =
      doc.contains("link_capsules") ? readLinkCapsules(doc["link_capsules"], chain)
                                    : std::vector<online::LinkCapsule>{};
  const Json& fingers = requireArray(field(doc, "fingers", ""), "fingers");
  if (fingers.empty()) throw InvalidInput("fingers", "needs at least one finger");
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    const std::string p = "fingers[" + std::to_string(f) + "]";
    const Json& entry = requireObject(fingers[f], p);
    rejectUnknownKeys(entry, p, {"name", "base"});
    const std::string name = readString(field(entry, "name", p), p + ".name");
    if (hand.model.fingerIndex(name) >= 0) throw InvalidInput(p + ".name", "is used twice");
    hand.model.finger_names.push_back(name);
    online::FingerModel model = chain;
    model.base = readTransform(field(entry, "base", p), p + ".base");
    hand.model.fingers.push_back(model);
    hand.model.lower.push_back(lower);
    hand.model.upper.push_back(upper);
    hand.model.link_capsules.push_back(link_capsules);
  }
  if (doc.contains("palm_plates")) hand.model.palm_plates = readPalmPlates(doc["palm_plates"]);
  if (doc.contains("sensors")) hand.sensors = readSensors(doc["sensors"]);
  if (doc.contains("abduction")) readAbduction(doc["abduction"], hand.model);
  online::validateHandModel(hand.model);
  if (doc.contains("fingertip_cloud")) {
    // Relative to the hand file, like every path a configuration file names.
    std::filesystem::path cloud(readString(doc["fingertip_cloud"], "fingertip_cloud"));
    if (cloud.is_relative()) cloud = std::filesystem::path(path).parent_path() / cloud;
    hand.fingertip_cloud = loadFingertipCloud(cloud.string());
    for (auto& finger : hand.model.fingers) finger.pad_normal = online::padNormalAt(*hand.fingertip_cloud, finger.tip);
  }
  return hand;
}

online::FingertipCloud loadFingertipCloud(const std::string& path) {
  const Json doc = readDocumentFile(path);
  requireObject(doc, path);
  online::FingertipCloud cloud;
  const Json& nodes = requireArray(field(doc, "nodes", ""), "nodes");
  cloud.nodes.resize(3, static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    cloud.nodes.col(static_cast<Eigen::Index>(n)) =
        readVector3(nodes[n], "nodes[" + std::to_string(n) + "]");
  }
  const Json& corners = requireArray(field(doc, "corner_nodes", ""), "corner_nodes");
  const Json& array = requireArray(field(doc, "corner_array", ""), "corner_array");
  if (corners.size() != 4 || array.size() != 4)
    throw InvalidInput("corner_nodes", "needs exactly 4 corners, as corner_array");
  for (int k = 0; k < 4; ++k) {
    cloud.corner_nodes[k] = readInteger(corners[k], "corner_nodes[" + std::to_string(k) + "]");
    const Json& a = array[k];
    if (!a.is_array() || a.size() != 2)
      throw InvalidInput("corner_array[" + std::to_string(k) + "]", "must be [x, y] (m)");
    cloud.corner_array[k] =
        Eigen::Vector2d(readNumber(a[0], "corner_array"), readNumber(a[1], "corner_array"));
  }
  online::validateFingertipCloud(cloud);
  return cloud;
}

std::vector<double> jointTorqueLimits(const HandConfig& hand) {
  std::vector<double> out;
  for (int f = 0; f < hand.model.fingerCount(); ++f)
    for (int k = 0; k < hand.model.fingers[f].actuated_count; ++k) out.push_back(hand.joints[static_cast<std::size_t>(k)].torque_limit);
  return out;
}

}  // namespace graspd::config
