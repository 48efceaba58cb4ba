// The scene's MJCF, generated (see the header).
#include "mocks/mjcf_model.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "mocks/fingertip_sphere.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::mocks {

namespace {

constexpr double kMassSphereRadius = 0.005;  // m: the point masses' inertia, 2/5 m r²
constexpr double kMasslessBody = 1e-6;       // kg for a row without a mass: MuJoCo wants one; its gravity stays below 1e-6 N·m

std::string vec(const Vector3& v) {
  std::ostringstream out;
  out << std::setprecision(12) << v.x() << ' ' << v.y() << ' ' << v.z();
  return out.str();
}

std::string num(double x) {
  std::ostringstream out;
  out << std::setprecision(12) << x;
  return out.str();
}

// pos="…" quat="w x y z" of a transform.
std::string placement(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  std::ostringstream out;
  out << "pos=\"" << vec(t.translation()) << "\" quat=\"" << std::setprecision(12) << q.w() << ' ' << q.x() << ' '
      << q.y() << ' ' << q.z() << '"';
  return out.str();
}

Eigen::Isometry3d dhTransform(const online::DhRow& row) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(row.alpha, Vector3::UnitX()));
  t.translate(Vector3(row.a, 0.0, 0.0));
  t.rotate(Eigen::AngleAxisd(row.theta, Vector3::UnitZ()));
  t.translate(Vector3(0.0, 0.0, row.d));
  return t;
}

// The first row each actuated joint drives: the row its hinge (and motor) sits on.
std::vector<int> ownRows(const online::FingerModel& finger) {
  std::vector<int> own(static_cast<std::size_t>(finger.actuated_count), -1);
  for (int i = 0; i < static_cast<int>(finger.rows.size()); ++i) {
    const int s = finger.rows[static_cast<std::size_t>(i)].source;
    if (s >= 0 && own[static_cast<std::size_t>(s)] < 0) own[static_cast<std::size_t>(s)] = i;
  }
  for (int j = 0; j < finger.actuated_count; ++j)
    if (own[static_cast<std::size_t>(j)] < 0) throw online::InvalidInput("dh_rows", "every actuated joint drives a row");
  return own;
}

void writeInertial(std::ostream& out, const online::FingerModel& finger, int row, const std::string& indent) {
  double mass = 0.0;
  Vector3 centre = Vector3::Zero();
  for (const auto& m : finger.masses)
    if (m.row == row && m.mass > 0.0) {
      centre = (centre * mass + m.center * m.mass) / (mass + m.mass);
      mass += m.mass;
    }
  if (mass <= 0.0) mass = kMasslessBody;
  const double inertia = 0.4 * mass * kMassSphereRadius * kMassSphereRadius;
  out << indent << "<inertial pos=\"" << vec(centre) << "\" mass=\"" << num(mass) << "\" diaginertia=\"" << num(inertia)
      << ' ' << num(inertia) << ' ' << num(inertia) << "\"/>\n";
}

// The hand's joint stops are mechanical: MuJoCo's default soft limits let a link pass its range
// by degrees under load, which graspd's sample checks rightly call implausible. Impedance 0.9999
// and a time constant of two steps, as the coupling.
std::string hardLimit(const WorldConfig& config) {
  return "solreflimit=\"" + num(2.0 / config.mujoco.rate) + " 1\" solimplimit=\"0.9999 0.9999 0.001\"";
}

struct FingerContext {
  const WorldConfig& config;
  int f;
  const std::string& name;
  const online::FingerModel& model;
  std::vector<int> own;
};

void writeJoint(std::ostream& out, const FingerContext& c, int row, const std::string& indent) {
  const online::DhRow& r = c.model.rows[static_cast<std::size_t>(row)];
  if (r.source < 0) return;
  const auto j = static_cast<std::size_t>(r.source);
  const double lower = c.config.hand.model.lower[static_cast<std::size_t>(c.f)](r.source);
  const double upper = c.config.hand.model.upper[static_cast<std::size_t>(c.f)](r.source);
  if (c.own[j] == row) {
    out << indent << "<joint name=\"" << mjcfJointName(c.name, c.config.hand.joints[j].name)
        << "\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\"" << num(lower) << ' ' << num(upper)
        << "\" damping=\"" << num(c.config.hand_settings.link_damping) << "\" armature=\"" << num(c.config.mujoco.link_armature)
        << "\" " << hardLimit(c.config) << "/>\n";
  } else {
    // The coupled row: its range follows its source's through the ratio (held by the equality).
    const double a = r.ratio * lower, b = r.ratio * upper;
    out << indent << "<joint name=\"" << mjcfRowName(c.name, row) << "\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\""
        << num(std::min(a, b) - 0.01) << ' ' << num(std::max(a, b) + 0.01) << "\" " << hardLimit(c.config) << "/>\n";
  }
}

void writeRowGeoms(std::ostream& out, const FingerContext& c, int row, const std::string& indent) {
  for (const auto& capsule : c.config.hand.model.link_capsules[static_cast<std::size_t>(c.f)])
    if (capsule.row == row)
      out << indent << "<geom class=\"hand\" type=\"capsule\" fromto=\"" << vec(capsule.from) << ' ' << vec(capsule.to)
          << "\" size=\"" << num(capsule.radius) << "\"/>\n";
  if (row == static_cast<int>(c.model.rows.size()) - 1)
    out << indent << "<geom class=\"hand\" name=\"" << mjcfTipName(c.name) << "\" type=\"sphere\" pos=\""
        << vec(fingertipSphereCentre(c.config.hand, c.f, c.config.hand_settings.contact_radius)) << "\" size=\""
        << num(c.config.hand_settings.contact_radius) << "\"/>\n";
}

void writeFinger(std::ostream& out, const FingerContext& c) {
  out << "      <body name=\"" << c.name << "_base\" " << placement(c.model.base) << ">\n";
  std::string indent = "        ";
  for (int i = 0; i < static_cast<int>(c.model.rows.size()); ++i) {
    out << indent << "<body name=\"" << mjcfRowName(c.name, i) << "\" "
        << placement(dhTransform(c.model.rows[static_cast<std::size_t>(i)])) << ">\n";
    indent += "  ";
    writeInertial(out, c.model, i, indent);
    writeJoint(out, c, i, indent);
    writeRowGeoms(out, c, i, indent);
  }
  for (int i = static_cast<int>(c.model.rows.size()); i >= 0; --i) {
    indent.resize(indent.size() - 2);
    out << indent << "</body>\n";
  }
}

// The palm plates as convex meshes: each corner offset both ways along the plate's normal.
void writePalmAssets(std::ostream& out, const WorldConfig& config) {
  for (std::size_t k = 0; k < config.hand.model.palm_plates.size(); ++k) {
    const auto& plate = config.hand.model.palm_plates[k];
    const Vector3 normal = (plate.corners[1] - plate.corners[0]).cross(plate.corners[2] - plate.corners[0]).normalized();
    const double half = std::max(plate.half_thickness, 1e-4);
    out << "    <mesh name=\"palm_plate_" << k << "\" vertex=\"";
    for (const Vector3& corner : plate.corners)
      out << vec(corner + half * normal) << ' ' << vec(corner - half * normal) << ' ';
    out << "\"/>\n";
  }
}

// The object's geom from the shape the penalty world also uses (its kind and half extents: a
// cylinder's axis is z of {O}, as MuJoCo's).
std::string objectGeom(const WorldConfig& config) {
  const planner::ObjectShape& shape = *config.object_model.model;
  const Vector3 half = shape.halfExtents();
  std::ostringstream out;
  out << "<geom name=\"object\" class=\"object\" mass=\"" << num(config.object.mass) << "\" ";
  if (shape.kind() == "sphere") out << "type=\"sphere\" size=\"" << num(half.x()) << '"';
  else if (shape.kind() == "cylinder") out << "type=\"cylinder\" size=\"" << num(half.x()) << ' ' << num(half.z()) << '"';
  else if (shape.kind() == "box") out << "type=\"box\" size=\"" << vec(half) << '"';
  else if (shape.kind() == "ellipsoid") out << "type=\"ellipsoid\" size=\"" << vec(half) << '"';
  else throw online::InvalidInput("object.shape", "no MuJoCo geom for '" + std::string(shape.kind()) + "'");
  out << "/>";
  return out.str();
}

}  // namespace

std::string mjcfPhysics(const WorldConfig& config) {
  std::ostringstream out;
  out << "  <option timestep=\"" << num(1.0 / config.mujoco.rate) << "\" gravity=\"0 0 " << num(-config.object.gravity)
      << "\" cone=\"elliptic\" impratio=\"" << num(config.mujoco.impratio) << "\" noslip_iterations=\""
      << config.mujoco.noslip_iterations << "\" integrator=\"Euler\"/>\n";
  const double mu = config.object.friction;
  const double rolling = config.object.rolling_resistance * config.object_model.model->halfExtents().minCoeff();
  const std::string solref = num(config.mujoco.contact_time_constant) + ' ' + num(config.mujoco.contact_damping_ratio);
  // contype/conaffinity: hand 1/0 (never with itself), object 2/1, table 4/3; friction mixes by
  // the larger of each pair, so the table's torsion and rolling apply only against the table.
  out << "  <default>\n"
      << "    <geom solref=\"" << solref << "\" friction=\"" << num(mu) << " 0 0\"/>\n"
      << "    <default class=\"hand\"><geom contype=\"1\" conaffinity=\"0\" condim=\"3\" rgba=\"0.7 0.7 0.75 1\"/></default>\n"
      << "    <default class=\"object\"><geom contype=\"2\" conaffinity=\"1\" condim=\"3\" rgba=\"0.2 0.5 0.9 1\"/></default>\n"
      << "    <default class=\"table\"><geom contype=\"4\" conaffinity=\"3\" condim=\"6\" friction=\"" << num(mu) << " 0.001 "
      << num(rolling) << "\" rgba=\"0.6 0.5 0.4 1\"/></default>\n"
      << "  </default>\n";
  return out.str();
}

std::string mjcfRowName(const std::string& finger, int row) { return finger + "_row" + std::to_string(row); }
std::string mjcfJointName(const std::string& finger, const std::string& joint) { return finger + "_" + joint; }
std::string mjcfTipName(const std::string& finger) { return finger + "_tip"; }

std::string mjcfFromWorld(const WorldConfig& config) {
  const auto& hand = config.hand.model;
  std::ostringstream out;
  out << "<mujoco model=\"graspd mock_world\">\n"
      << "  <!-- Generated by mock_world from the hand file and the world config (mocks/world/include/mocks/mjcf_model.hpp). -->\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n";
  out << mjcfPhysics(config);
  out << "  <asset>\n";
  writePalmAssets(out, config);
  out << "  </asset>\n  <worldbody>\n";
  if (config.object.table_height)
    out << "    <geom name=\"table\" class=\"table\" type=\"plane\" pos=\"0 0 " << num(*config.object.table_height)
        << "\" size=\"2 2 0.01\"/>\n";
  out << "    <body name=\"object\" " << placement(config.object_model.pose) << ">\n"
      << "      <freejoint name=\"object\"/>\n      " << objectGeom(config) << "\n    </body>\n";
  out << "    <body name=\"wrist\" mocap=\"true\" " << placement(config.wrist) << ">\n";
  for (std::size_t k = 0; k < hand.palm_plates.size(); ++k)
    out << "      <geom class=\"hand\" type=\"mesh\" mesh=\"palm_plate_" << k << "\"/>\n";
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const auto& model = hand.fingers[static_cast<std::size_t>(f)];
    writeFinger(out, {config, f, hand.finger_names[static_cast<std::size_t>(f)], model, ownRows(model)});
  }
  // The steel-wire coupling is rigid: MuJoCo's constraints are soft, and with the distal link's
  // 1e-6 kg·m² a default equality let it stray 24 mrad under a grasp's torque. Impedance 0.9999
  // leaves (1 − d) of it, 0.1 mrad; the time constant is two steps, the stiffest MuJoCo allows.
  const double coupling_time = 2.0 / config.mujoco.rate;
  out << "    </body>\n  </worldbody>\n  <equality>\n";
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const auto& model = hand.fingers[static_cast<std::size_t>(f)];
    const std::string& name = hand.finger_names[static_cast<std::size_t>(f)];
    const auto own = ownRows(model);
    for (int i = 0; i < static_cast<int>(model.rows.size()); ++i) {
      const auto& r = model.rows[static_cast<std::size_t>(i)];
      if (r.source < 0 || own[static_cast<std::size_t>(r.source)] == i) continue;
      out << "    <joint joint1=\"" << mjcfRowName(name, i) << "\" joint2=\""
          << mjcfJointName(name, config.hand.joints[static_cast<std::size_t>(r.source)].name) << "\" polycoef=\"0 "
          << num(r.ratio) << " 0 0 0\" solref=\"" << num(coupling_time) << " 1\" solimp=\"0.9999 0.9999 0.001\"/>\n";
    }
  }
  out << "  </equality>\n  <actuator>\n";
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const std::string& name = hand.finger_names[static_cast<std::size_t>(f)];
    for (int j = 0; j < hand.fingers[static_cast<std::size_t>(f)].actuated_count; ++j) {
      const auto& joint = config.hand.joints[static_cast<std::size_t>(j)];
      out << "    <position name=\"" << mjcfJointName(name, joint.name) << "\" joint=\"" << mjcfJointName(name, joint.name)
          << "\" kp=\"" << num(joint.stiffness) << "\"/>\n";
    }
  }
  out << "  </actuator>\n</mujoco>\n";
  return out.str();
}

}  // namespace graspd::mocks
