// Reading graspd's configuration file; see daemon_config.hpp and docs/configuration.md.
#include "config/daemon_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "config/document_file.hpp"
#include "config/plan_request.hpp"
#include "planner/fingertip_contact.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::config {

namespace fs = std::filesystem;

ConfigError::ConfigError(std::string file, int line, std::string key, const std::string& expectation)
    : std::runtime_error(file + ":" + (line > 0 ? std::to_string(line) + ":" : std::string()) + " " +
                         key + ": " + expectation),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

namespace {

// Typed reads of one file with its lines: every failure names file, line and key path.
class Reader {
 public:
  Reader(std::string file, SourceLines lines) : file_(std::move(file)), lines_(std::move(lines)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& expectation) const {
    throw ConfigError(file_, lineOf(key), key, expectation);
  }
  int lineOf(std::string key) const {
    // A missing key is reported at its nearest written parent.
    while (!key.empty()) {
      if (const auto it = lines_.find(key); it != lines_.end()) return it->second;
      const auto cut = key.find_last_of(".[");
      key = cut == std::string::npos ? std::string() : key.substr(0, cut);
    }
    return 0;
  }
  const Json& object(const Json& parent, const std::string& path,
                     std::initializer_list<const char*> allowed) const {
    if (!parent.is_object()) fail(path.empty() ? "(top level)" : path, "expected a mapping");
    for (const auto& item : parent.items()) {
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || item.key() == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!known) fail(fieldPath(path, item.key()), "unknown key; expected one of: " + list);
    }
    return parent;
  }
  double number(const Json& parent, const std::string& path, const char* key, double fallback,
                double min, double max, double scale = 1.0) const {
    const std::string field = fieldPath(path, key);
    if (!parent.contains(key)) return fallback;
    const Json& v = parent[key];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < min ||
        v.get<double>() > max)
      fail(field, "expected a number in [" + trim(min) + ", " + trim(max) + "], got " + v.dump());
    return v.get<double>() * scale;
  }
  int integer(const Json& parent, const std::string& path, const char* key, int fallback, int min,
              int max) const {
    const double v = number(parent, path, key, fallback, min, max);
    if (v != std::floor(v)) fail(fieldPath(path, key), "expected an integer");
    return static_cast<int>(v);
  }
  bool boolean(const Json& parent, const std::string& path, const char* key, bool fallback) const {
    if (!parent.contains(key)) return fallback;
    if (!parent[key].is_boolean()) fail(fieldPath(path, key), "expected true or false");
    return parent[key].get<bool>();
  }
  std::string text(const Json& parent, const std::string& path, const char* key,
                   std::optional<std::string> fallback) const {
    if (!parent.contains(key)) {
      if (fallback) return *fallback;
      fail(fieldPath(path, key), "required, not given");
    }
    if (!parent[key].is_string() || parent[key].get<std::string>().empty())
      fail(fieldPath(path, key), "expected a non-empty string");
    return parent[key].get<std::string>();
  }
  Eigen::Vector3d vector3(const Json& parent, const std::string& path, const char* key,
                          const Eigen::Vector3d& fallback) const {
    if (!parent.contains(key)) return fallback;
    try {
      return readVector3(parent[key], fieldPath(path, key));
    } catch (const online::InvalidInput& e) {
      fail(e.field(), std::string(e.what()).substr(e.field().size() + 2));
    }
  }
  const std::string& file() const { return file_; }

  static std::string trim(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

 private:
  std::string file_;
  SourceLines lines_;
};

std::string resolve(const fs::path& base, const std::string& p) {
  const fs::path path(p);
  return (path.is_absolute() ? path : base / path).lexically_normal().string();
}

DriverChoice readDriver(const Reader& r, const Json& drivers, const char* kind) {
  const std::string path = fieldPath("drivers", kind);
  if (!drivers.contains(kind)) r.fail(path, "required: the plugin and parameters of the " + std::string(kind) + " driver");
  const Json& d = r.object(drivers[kind], path, {"plugin", "parameters"});
  DriverChoice choice;
  choice.plugin = r.text(d, path, "plugin", std::nullopt);
  if (d.contains("parameters")) {
    const std::string ppath = fieldPath(path, "parameters");
    if (!d["parameters"].is_object()) r.fail(ppath, "expected a mapping of parameter names to values");
    for (const auto& item : d["parameters"].items()) {
      const Json& v = item.value();
      if (v.is_string()) choice.parameters.emplace_back(item.key(), v.get<std::string>());
      else if (v.is_number_integer()) choice.parameters.emplace_back(item.key(), std::to_string(v.get<long long>()));
      else if (v.is_number()) choice.parameters.emplace_back(item.key(), Reader::trim(v.get<double>()));
      else r.fail(fieldPath(ppath, item.key()), "expected a string or a number");
    }
  }
  return choice;
}

LoopConfig readLoop(const Reader& r, const Json& doc) {
  LoopConfig c;
  if (!doc.contains("loop")) return c;
  const Json& l = r.object(doc["loop"], "loop",
                           {"rate_hz", "priority", "cpu", "realtime", "lock_memory",
                            "overrun_budget", "overrun_drain", "flight_recorder_cycles"});
  c.rate_hz = r.number(l, "loop", "rate_hz", c.rate_hz, 50.0, 10000.0);
  c.priority = r.integer(l, "loop", "priority", c.priority, 1, 98);
  c.cpu = r.integer(l, "loop", "cpu", c.cpu, -1, 1023);
  const std::string policy = r.text(l, "loop", "realtime", std::string("warn"));
  if (policy != "warn" && policy != "require")
    r.fail("loop.realtime", "expected \"warn\" (run without privileges, saying so) or \"require\"");
  c.realtime = policy == "require" ? RealtimeRequirement::Require : RealtimeRequirement::Warn;
  c.lock_memory = r.boolean(l, "loop", "lock_memory", c.lock_memory);
  c.overrun_budget = r.number(l, "loop", "overrun_budget", c.overrun_budget, 1.0, 1e6);
  c.overrun_drain = r.number(l, "loop", "overrun_drain", c.overrun_drain, 0.0, 0.5);
  c.flight_recorder_cycles = r.integer(l, "loop", "flight_recorder_cycles", c.flight_recorder_cycles, 10, 1000000);
  return c;
}

WorkerConfig readWorker(const Reader& r, const Json& doc) {
  WorkerConfig c;
  if (!doc.contains("worker")) return c;
  const Json& w = r.object(doc["worker"], "worker", {"nice", "planner_threads", "poll_ms"});
  c.nice = r.integer(w, "worker", "nice", c.nice, -20, 19);
  c.planner_threads = r.integer(w, "worker", "planner_threads", c.planner_threads, 1, 64);
  c.poll_ms = r.number(w, "worker", "poll_ms", c.poll_ms, 0.05, 100.0);
  return c;
}

LimitsConfig readLimits(const Reader& r, const Json& doc) {
  LimitsConfig c;
  if (!doc.contains("limits")) return c;
  const std::string p = "limits";
  const Json& l = r.object(doc["limits"], p,
                           {"motor_speed_deg_s", "closing_speed_deg_s", "opening_speed_deg_s",
                            "torque_margin", "fingertip_force", "approach_speed", "transfer_speed",
                            "approach_angular_speed_deg_s", "workspace", "object_mass", "object_radius", "friction",
                            "pad_tilt_max_deg", "fingertip_contact_radius", "plan_held_forces"});
  c.motor_speed = r.number(l, p, "motor_speed_deg_s", c.motor_speed, 1.0, 1000.0, online::kRadiansPerDegree);
  c.closing_speed = r.number(l, p, "closing_speed_deg_s", c.closing_speed, 1.0, 500.0, online::kRadiansPerDegree);
  c.opening_speed = r.number(l, p, "opening_speed_deg_s", c.opening_speed, 1.0, 500.0, online::kRadiansPerDegree);
  c.torque_margin = r.number(l, p, "torque_margin", c.torque_margin, 0.1, 1.0);
  c.fingertip_force = r.number(l, p, "fingertip_force", c.fingertip_force, 0.1, 100.0);
  c.approach_speed = r.number(l, p, "approach_speed", c.approach_speed, 0.001, 1.0);
  c.transfer_speed = r.number(l, p, "transfer_speed", c.transfer_speed, 0.001, 2.0);
  c.approach_angular_speed = r.number(l, p, "approach_angular_speed_deg_s", c.approach_angular_speed, 1.0, 180.0, online::kRadiansPerDegree);
  c.object_mass = r.number(l, p, "object_mass", c.object_mass, 0.001, 50.0);
  if (l.contains("pad_tilt_max_deg"))
    c.pad_tilt_max = r.number(l, p, "pad_tilt_max_deg", 0.0, 1.0, 180.0, online::kRadiansPerDegree);
  c.fingertip_contact_radius = r.number(l, p, "fingertip_contact_radius", c.fingertip_contact_radius, 0.0, planner::kMaxContactRadius);
  if (c.fingertip_contact_radius > 0.0 && !c.pad_tilt_max)
    r.fail(p + ".fingertip_contact_radius", "is the pad's sphere: it needs limits.pad_tilt_max_deg");
  c.plan_held_forces = r.boolean(l, p, "plan_held_forces", c.plan_held_forces);
  c.object_radius = r.number(l, p, "object_radius", c.object_radius, 0.005, 2.0);
  if (l.contains("friction")) {
    const std::string fp = "limits.friction";
    const Json& f = r.object(l["friction"], fp, {"min", "max"});
    c.friction_min = r.number(f, fp, "min", c.friction_min, 0.001, 10.0);
    c.friction_max = r.number(f, fp, "max", c.friction_max, 0.001, 10.0);
    if (c.friction_max < c.friction_min) r.fail(fp + ".max", "expected at least limits.friction.min");
  }
  if (l.contains("workspace")) {
    const std::string wp = "limits.workspace";
    const Json& w = r.object(l["workspace"], wp, {"center", "radius", "table_height", "table_clearance"});
    c.workspace_center = r.vector3(w, wp, "center", c.workspace_center);
    c.workspace_radius = r.number(w, wp, "radius", c.workspace_radius, 0.01, 10.0);
    if (w.contains("table_height")) c.table_height = r.number(w, wp, "table_height", 0.0, -10.0, 10.0);
    c.table_clearance = r.number(w, wp, "table_clearance", c.table_clearance, 0.0, 0.05);
  }
  return c;
}

ContactConfig readContact(const Reader& r, const Json& doc) {
  ContactConfig c;
  if (!doc.contains("contact")) return c;
  const std::string p = "contact";
  const Json& t = r.object(doc["contact"], p,
                           {"on_load", "off_load", "debounce_frames", "noise_floor", "pitch",
                            "torque_residual_threshold", "stop_kept_deflection", "resolve_distance", "slip_distance",
                            "lost_cycles", "lost_torque_fraction"});
  c.on_load = r.number(t, p, "on_load", c.on_load, 1.0, 1e6);
  c.off_load = r.number(t, p, "off_load", c.off_load, 0.0, 1e6);
  if (c.off_load >= c.on_load) r.fail("contact.off_load", "expected less than contact.on_load (the hysteresis band)");
  c.debounce_frames = r.integer(t, p, "debounce_frames", c.debounce_frames, 1, 100);
  c.noise_floor = r.integer(t, p, "noise_floor", c.noise_floor, 0, 254);
  c.pitch = r.number(t, p, "pitch", c.pitch, 1e-4, 0.05);
  c.torque_residual_threshold = r.number(t, p, "torque_residual_threshold", c.torque_residual_threshold, 0.0, 100.0);
  c.stop_kept_deflection = r.number(t, p, "stop_kept_deflection", c.stop_kept_deflection, 0.0, 1.0);
  c.resolve_distance = r.number(t, p, "resolve_distance", c.resolve_distance, 1e-5, 0.05);
  c.slip_distance = r.number(t, p, "slip_distance", c.slip_distance, 1e-4, 0.1);
  c.lost_cycles = r.integer(t, p, "lost_cycles", c.lost_cycles, 1, 100000);
  c.lost_torque_fraction = r.number(t, p, "lost_torque_fraction", c.lost_torque_fraction, 0.0, 1.0);
  return c;
}

UncertaintyConfig readUncertainty(const Reader& r, const Json& doc) {
  UncertaintyConfig c;
  if (!doc.contains("uncertainty")) return c;
  const std::string p = "uncertainty";
  const Json& u = r.object(doc["uncertainty"], p, {"contact_uncertainty", "center_of_mass_uncertainty", "joint_error_deg"});
  c.contact_uncertainty = r.number(u, p, "contact_uncertainty", c.contact_uncertainty, 0.0, 0.05);
  c.center_of_mass_uncertainty = r.number(u, p, "center_of_mass_uncertainty", c.center_of_mass_uncertainty, 0.0, 0.5);
  c.joint_error = r.number(u, p, "joint_error_deg", c.joint_error / online::kRadiansPerDegree, 0.0, 20.0, online::kRadiansPerDegree);
  return c;
}

TimeoutConfig readTimeouts(const Reader& r, const Json& doc) {
  TimeoutConfig c;
  if (!doc.contains("timeouts_s")) return c;
  const std::string p = "timeouts_s";
  const Json& t = r.object(doc["timeouts_s"], p, {"planning", "reaching", "closing", "contact", "force", "holding", "task_state", "release", "shutdown"});
  c.planning = r.number(t, p, "planning", c.planning, 0.1, 3600.0);
  c.reaching = r.number(t, p, "reaching", c.reaching, 0.1, 3600.0);
  c.closing = r.number(t, p, "closing", c.closing, 0.1, 3600.0);
  c.contact = r.number(t, p, "contact", c.contact, 0.01, 3600.0);
  c.force = r.number(t, p, "force", c.force, 0.01, 3600.0);
  c.holding = r.number(t, p, "holding", c.holding, 0.1, 3600.0);
  c.task_state = r.number(t, p, "task_state", c.task_state, 0.1, 3600.0);
  c.release = r.number(t, p, "release", c.release, 0.1, 3600.0);
  c.shutdown = r.number(t, p, "shutdown", c.shutdown, 0.1, 25.0);  // systemd's TimeoutStopSec is 30 s
  return c;
}

SequenceConfig readSequence(const Reader& r, const Json& doc, const HandConfig& hand) {
  SequenceConfig c;
  const int joints = hand.model.jointCount();
  // Left out, the open hand is every joint at zero or, where zero lies outside its limits, at
  // the nearest limit (the DLR/HIT II's flexions start at 5°): a posture the hand can reach.
  const int per_finger = static_cast<int>(hand.joints.size());
  c.open_posture.resize(joints);
  for (int j = 0; j < joints; ++j)
    c.open_posture[j] = std::clamp(0.0, hand.model.lower[j / per_finger][j % per_finger], hand.model.upper[j / per_finger][j % per_finger]);
  if (!doc.contains("sequence")) return c;
  const std::string p = "sequence";
  const Json& s = r.object(doc["sequence"], p, {"open_posture_deg", "approach_distance", "preshape_opening_deg", "preshape_standoff", "approach_clearance", "put_down_clearance", "lift_height", "settle_time", "force_ramp_time", "hold_time", "overshoot_deg", "grasp_attempts"});
  if (s.contains("open_posture_deg")) {
    const Json& o = s["open_posture_deg"];
    const std::string op = "sequence.open_posture_deg";
    if (!o.is_array() || (static_cast<int>(o.size()) != per_finger && static_cast<int>(o.size()) != joints))
      r.fail(op, "expected " + std::to_string(per_finger) + " angles (every finger alike) or " + std::to_string(joints));
    for (int j = 0; j < joints; ++j) {
      const int k = static_cast<int>(o.size()) == joints ? j : j % per_finger;
      const std::string item = op + "[" + std::to_string(k) + "]";
      if (!o[k].is_number()) r.fail(item, "expected a number (degrees)");
      c.open_posture[j] = o[k].get<double>() * online::kRadiansPerDegree;
      const int f = j / per_finger, a = j % per_finger;
      if (c.open_posture[j] < hand.model.lower[f][a] - 1e-9 || c.open_posture[j] > hand.model.upper[f][a] + 1e-9)
        r.fail(item, "outside the joint limits of " + hand.joints[a].name);
    }
  }
  c.approach_distance = r.number(s, p, "approach_distance", c.approach_distance, 0.0, 0.5);
  c.preshape_opening = r.number(s, p, "preshape_opening_deg", c.preshape_opening / online::kRadiansPerDegree, 0.0, 90.0, online::kRadiansPerDegree);
  c.preshape_standoff = r.number(s, p, "preshape_standoff", c.preshape_standoff, 0.0, 0.1);
  c.approach_clearance = r.number(s, p, "approach_clearance", c.approach_clearance, 0.0, 0.1);
  c.put_down_clearance = r.number(s, p, "put_down_clearance", c.put_down_clearance, 0.0, 0.02);
  c.lift_height = r.number(s, p, "lift_height", c.lift_height, 0.0, 0.5);
  c.settle_time = r.number(s, p, "settle_time", c.settle_time, 0.0, 60.0);
  c.force_ramp_time = r.number(s, p, "force_ramp_time", c.force_ramp_time, 0.0, 10.0);
  c.hold_time = r.number(s, p, "hold_time", c.hold_time, 0.0, 3600.0);
  c.overshoot = r.number(s, p, "overshoot_deg", c.overshoot / online::kRadiansPerDegree, 0.0, 45.0, online::kRadiansPerDegree);
  c.grasp_attempts = r.integer(s, p, "grasp_attempts", c.grasp_attempts, 1, 5);
  return c;
}

std::vector<ObjectEntry> readObjects(const Reader& r, const Json& doc) {
  std::vector<ObjectEntry> out;
  if (!doc.contains("objects")) return out;
  if (!doc["objects"].is_object()) r.fail("objects", "expected a mapping of object names to objects");
  for (const auto& item : doc["objects"].items()) {
    const std::string p = fieldPath("objects", item.key());
    const Json& o = r.object(item.value(), p, {"shape", "dimensions", "mass", "friction"});
    ObjectEntry e;
    e.name = item.key();
    e.mass = r.number(o, p, "mass", 0.0, 1e-4, 100.0);
    e.friction = r.number(o, p, "friction", 0.0, 0.01, 5.0);
    if (!o.contains("mass")) r.fail(fieldPath(p, "mass"), "required (kg)");
    if (!o.contains("friction")) r.fail(fieldPath(p, "friction"), "required (μ)");
    e.object = Json{{"shape", o.value("shape", Json())}, {"dimensions", o.value("dimensions", Json())}};
    try {
      (void)parseObjectRequest(e.object);
    } catch (const online::InvalidInput& error) {
      r.fail(fieldPath(p, error.field().substr(error.field().find('.') + 1)),
             std::string(error.what()).substr(error.field().size() + 2));
    }
    out.push_back(std::move(e));
  }
  return out;
}

// dds.security: a role's folder (`directory`, make_dds_pki.sh's names) and/or the six files
// one by one (each overrides the folder's), relative to the configuration's folder.
DdsSecurityFiles readDdsSecurity(const Reader& r, const Json& d, const fs::path& base) {
  const char* p = "dds.security";
  const Json& s = r.object(d["security"], p, {"directory", "identity_ca", "permissions_ca", "certificate", "private_key", "governance", "permissions"});
  DdsSecurityFiles f;
  if (s.contains("directory")) f = securityFilesIn(resolve(base, r.text(s, p, "directory", std::nullopt)));
  for (const auto& [key, path] : {std::pair<const char*, std::string*>{"identity_ca", &f.identity_ca},
                                  {"permissions_ca", &f.permissions_ca}, {"certificate", &f.certificate},
                                  {"private_key", &f.private_key}, {"governance", &f.governance},
                                  {"permissions", &f.permissions}})
    if (s.contains(key)) *path = resolve(base, r.text(s, p, key, std::nullopt));
  if (f.certificate.empty()) r.fail(fieldPath(p, "certificate"), "required: graspd's certificate (or `directory`, a role's folder of make_dds_pki.sh)");
  if (const auto problem = securityFilesProblem(f, p)) r.fail(problem->field, problem->message);
  return f;
}

DdsConfig readDds(const Reader& r, const Json& doc, const fs::path& base) {
  DdsConfig c;
  if (!doc.contains("dds")) return c;
  const Json& d = r.object(doc["dds"], "dds", {"domain", "interfaces", "status_rate_hz", "object_pose_max_age", "security", "allow_insecure_network"});
  c.domain = r.integer(d, "dds", "domain", c.domain, 0, 232);
  c.status_rate_hz = r.number(d, "dds", "status_rate_hz", c.status_rate_hz, 0.1, 1000.0);
  c.object_pose_max_age = r.number(d, "dds", "object_pose_max_age", c.object_pose_max_age, 0.01, 60.0);
  if (d.contains("interfaces")) {
    if (!d["interfaces"].is_array()) r.fail("dds.interfaces", "expected a list of interface names");
    for (std::size_t i = 0; i < d["interfaces"].size(); ++i) {
      const Json& name = d["interfaces"][i];
      if (!name.is_string() || name.get<std::string>().empty())
        r.fail("dds.interfaces[" + std::to_string(i) + "]", "expected an interface name");
      c.interfaces.push_back(name.get<std::string>());
    }
  }
  if (d.contains("security")) c.security = readDdsSecurity(r, d, base);
  c.allow_insecure_network = r.boolean(d, "dds", "allow_insecure_network", false);
  if (!c.interfaces.empty() && !c.security.enabled() && !c.allow_insecure_network)
    r.fail("dds.security", "required when dds.interfaces names a network interface ('" + c.interfaces.front() +
                               "'): without it anyone on that network may send goals and resets; give dds.security "
                               "(docs/dds.md, \"Security\"), or say dds.allow_insecure_network: true");
  return c;
}

PlausibilityConfig readPlausibility(const Reader& r, const Json& doc) {
  PlausibilityConfig c;
  // The PA10-7C's joint ranges, S1 S2 S3 E1 E2 W1 W2 (Mitsubishi's specification), degrees.
  constexpr double kPa10[7] = {177.0, 94.0, 174.0, 137.0, 255.0, 165.0, 255.0};
  for (const double limit : kPa10) c.arm_joint_limits.emplace_back(-limit * online::kRadiansPerDegree, limit * online::kRadiansPerDegree);
  if (!doc.contains("plausibility")) return c;
  const std::string p = "plausibility";
  const Json& q = r.object(doc["plausibility"], p, {"joint_tolerance_deg", "arm_joint_limits_deg", "workspace_margin",
                                                    "quaternion_tolerance", "tactile"});
  c.joint_tolerance = r.number(q, p, "joint_tolerance_deg", c.joint_tolerance / online::kRadiansPerDegree, 0.0, 30.0, online::kRadiansPerDegree);
  c.workspace_margin = r.number(q, p, "workspace_margin", c.workspace_margin, 0.0, 10.0);
  c.quaternion_tolerance = r.number(q, p, "quaternion_tolerance", c.quaternion_tolerance, 1e-9, 0.1);
  if (q.contains("arm_joint_limits_deg")) {
    const std::string ap = "plausibility.arm_joint_limits_deg";
    const Json& a = q["arm_joint_limits_deg"];
    if (!a.is_array() || a.empty() || a.size() > 7) r.fail(ap, "expected 1 to 7 pairs [lower, upper] of degrees");
    c.arm_joint_limits.clear();
    for (std::size_t j = 0; j < a.size(); ++j) {
      const std::string item = ap + "[" + std::to_string(j) + "]";
      if (!a[j].is_array() || a[j].size() != 2 || !a[j][0].is_number() || !a[j][1].is_number() ||
          !(a[j][0].get<double>() < a[j][1].get<double>()))
        r.fail(item, "expected [lower, upper] in degrees, lower < upper");
      c.arm_joint_limits.emplace_back(a[j][0].get<double>() * online::kRadiansPerDegree, a[j][1].get<double>() * online::kRadiansPerDegree);
    }
  }
  if (q.contains("tactile")) {
    const std::string tp = "plausibility.tactile";
    const Json& t = r.object(q["tactile"], tp, {"rows", "cols", "max_count"});
    c.tactile_rows = r.integer(t, tp, "rows", c.tactile_rows, 0, 64);
    c.tactile_cols = r.integer(t, tp, "cols", c.tactile_cols, 0, 64);
    c.tactile_max_count = r.integer(t, tp, "max_count", c.tactile_max_count, 1, 255);
  }
  return c;
}

// Every driver's io_priority parameter (its I/O thread's SCHED_FIFO priority) below the loop's.
void checkIoPriorities(const Reader& r, const DaemonConfig& c) {
  for (const auto& [kind, driver] : {std::pair<const char*, const DriverChoice*>{"hand", &c.hand_driver},
                                     {"arm", &c.arm_driver}, {"tactile", &c.tactile_driver}})
    for (const auto& [key, value] : driver->parameters) {
      if (key != "io_priority") continue;
      const std::string field = "drivers." + std::string(kind) + ".parameters.io_priority";
      char* end = nullptr;
      const long priority = std::strtol(value.c_str(), &end, 10);
      if (end == value.c_str() || *end != '\0' || priority < 0 || priority >= c.loop.priority)
        r.fail(field, "expected 0 (an ordinary thread) … " + std::to_string(c.loop.priority - 1) +
                          ": below loop.priority, so the I/O never preempts the control loop, got '" + value + "'");
    }
}

}  // namespace

std::vector<std::string> simulationValuesIn(const DaemonConfig& c) {
  std::vector<std::string> found;
  if (c.world != WorldKind::Hardware) return found;
  for (const auto& [kind, driver] : {std::pair<const char*, const DriverChoice*>{"hand", &c.hand_driver},
                                     {"arm", &c.arm_driver}, {"tactile", &c.tactile_driver}})
    for (const auto& [key, value] : driver->parameters)
      if (key == "endpoint" && value.find("/tmp/") != std::string::npos)
        found.push_back("drivers." + std::string(kind) + ".parameters.endpoint: '" + value +
                        "' is a socket under /tmp, the simulated world's (a hand on the bus is can0)");
  if (c.loop.realtime == RealtimeRequirement::Warn)
    found.push_back("loop.realtime: \"warn\" runs the loop without real-time privileges; on the hardware use \"require\"");
  if (c.loop.overrun_budget > 100.0 || c.loop.overrun_drain > 0.02)
    found.push_back("loop.overrun_budget/overrun_drain: a leaky bucket of (" + Reader::trim(c.loop.overrun_budget) + ", " +
                    Reader::trim(c.loop.overrun_drain) + ") lets the loop miss deadlines for ever; docs/faults.md states (100, 0.02)");
  return found;
}

DaemonConfig loadDaemonConfig(const std::string& path) {
  SourceLines lines;
  Json doc;
  try {
    doc = readDocumentFile(path, &lines);
  } catch (const online::InvalidInput& e) {
    throw ConfigError(path, 0, "(file)", std::string(e.what()).substr(e.field().size() + 2));
  }
  const Reader r(path, lines);
  r.object(doc, "", {"description", "hand", "plugin_directories", "drivers", "loop", "worker", "limits", "contact", "uncertainty", "timeouts_s", "sequence", "record_directory", "state_directory", "flight_records_kept", "objects", "dds", "plausibility", "world"});
  const fs::path base = fs::path(path).parent_path();
  DaemonConfig c;
  c.path = path;
  c.hand_path = resolve(base, r.text(doc, "", "hand", std::nullopt));
  try {
    c.hand = loadHandConfig(c.hand_path);
  } catch (const std::exception& e) {
    r.fail("hand", std::string("cannot load the hand model: ") + e.what());
  }
  if (!c.hand.fingertip_cloud) r.fail("hand", "the hand model has no fingertip_cloud (the tactile mapping needs it)");
  if (doc.contains("plugin_directories")) {
    const Json& dirs = doc["plugin_directories"];
    if (!dirs.is_array()) r.fail("plugin_directories", "expected a list of directories");
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const std::string key = "plugin_directories[" + std::to_string(i) + "]";
      if (!dirs[i].is_string()) r.fail(key, "expected a directory");
      c.plugin_directories.push_back(resolve(base, dirs[i].get<std::string>()));
    }
  }
  if (!doc.contains("drivers")) r.fail("drivers", "required: hand, arm and tactile drivers");
  const Json& drivers = r.object(doc["drivers"], "drivers", {"hand", "arm", "tactile"});
  c.hand_driver = readDriver(r, drivers, "hand");
  c.arm_driver = readDriver(r, drivers, "arm");
  c.tactile_driver = readDriver(r, drivers, "tactile");
  c.loop = readLoop(r, doc);
  c.worker = readWorker(r, doc);
  c.limits = readLimits(r, doc);
  c.contact = readContact(r, doc);
  c.uncertainty = readUncertainty(r, doc);
  c.timeouts = readTimeouts(r, doc);
  c.sequence = readSequence(r, doc, c.hand);
  c.record_directory = resolve(base, r.text(doc, "", "record_directory", std::string("/var/lib/graspd")));
  c.state_directory = resolve(base, r.text(doc, "", "state_directory", std::string("/var/lib/graspd")));
  c.flight_records_kept = r.integer(doc, "", "flight_records_kept", c.flight_records_kept, 1, 100000);
  c.objects = readObjects(r, doc);
  c.dds = readDds(r, doc, base);
  c.plausibility = readPlausibility(r, doc);
  const std::string world = r.text(doc, "", "world", std::string("hardware"));
  if (world != "hardware" && world != "simulation") r.fail("world", "expected \"hardware\" or \"simulation\"");
  c.world = world == "simulation" ? WorldKind::Simulation : WorldKind::Hardware;
  checkIoPriorities(r, c);
  return c;
}

}  // namespace graspd::config
