// graspd's state file; see grasp_state_file.hpp.
#include "service/grasp_state_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace graspd::service {

namespace {

constexpr std::uintmax_t kMaxBytes = 64 * 1024;

double finiteAt(const config::Json& list, std::size_t k, const std::string& field) {
  if (!list.is_array() || k >= list.size() || !list[k].is_number() || !std::isfinite(list[k].get<double>()))
    throw std::runtime_error(field + ": expected a finite number at [" + std::to_string(k) + "]");
  return list[k].get<double>();
}

Eigen::Isometry3d poseFrom(const config::Json& held, const std::string& key) {
  const config::Json& p = held.at(key);
  const config::Json& t = p.at("position");
  const config::Json& o = p.at("orientation");
  if (t.size() != 3 || o.size() != 4) throw std::runtime_error(key + ": expected a position [x, y, z] and an orientation [w, x, y, z]");
  const Eigen::Quaterniond q(finiteAt(o, 0, key), finiteAt(o, 1, key), finiteAt(o, 2, key), finiteAt(o, 3, key));
  if (std::abs(q.norm() - 1.0) > 1e-6) throw std::runtime_error(key + ".orientation: expected a unit quaternion");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(finiteAt(t, 0, key), finiteAt(t, 1, key), finiteAt(t, 2, key));
  return pose;
}

sequencer::HeldObject heldFrom(const config::Json& doc, int joints) {
  const config::Json& h = doc.at("held");
  sequencer::HeldObject held;
  held.goal_id = doc.value("goal", std::string());
  held.put_down = poseFrom(h, "put_down");
  held.pregrasp = poseFrom(h, "pregrasp");
  held.above = poseFrom(h, "above");
  const config::Json& opening = h.at("opening");
  if (!opening.is_array() || static_cast<int>(opening.size()) != joints)
    throw std::runtime_error("opening: expected " + std::to_string(joints) + " joint angles");
  held.opening.resize(joints);
  for (int j = 0; j < joints; ++j) held.opening[j] = finiteAt(opening, static_cast<std::size_t>(j), "opening");
  held.poses_known = true;
  held.since = h.value("since", std::string("the state file says so"));
  return held;
}

}  // namespace

config::Json graspStateJson(const GraspStateRecord& r) {
  config::Json doc = {{"format", "graspd-state 1"}, {"state", r.state}, {"goal", r.goal}, {"object_in_hand", r.held.has_value()}};
  if (r.held && r.held->poses_known)
    doc["held"] = {{"put_down", config::poseJson(r.held->put_down)},
                   {"pregrasp", config::poseJson(r.held->pregrasp)},
                   {"above", config::poseJson(r.held->above)},
                   {"opening", config::vectorJson(r.held->opening)},
                   {"since", r.held->since}};
  return doc;
}

std::optional<GraspStateRecord> readGraspState(const std::string& directory, int joints) {
  const std::filesystem::path path = std::filesystem::path(directory) / kGraspStateFileName;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  GraspStateRecord r;
  const auto unreadable = [&](const std::string& why) {
    r.held = sequencer::HeldObject{};
    r.held->since = "the state file " + path.string() + " is unreadable (" + why + ")";
    return r;
  };
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxBytes) return unreadable(ec ? ec.message() : "larger than 64 KiB");
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    const config::Json doc = config::Json::parse(text.str());
    if (doc.value("format", std::string()) != "graspd-state 1") return unreadable("not a graspd-state 1 document");
    r.state = doc.value("state", std::string());
    r.goal = doc.value("goal", std::string());
    if (!doc.value("object_in_hand", true)) return r;
    if (!doc.contains("held")) {
      r.held = sequencer::HeldObject{};
      r.held->goal_id = r.goal;
      r.held->since = "the state file says an object is in the hand (state " + r.state + ") without its poses";
      return r;
    }
    r.held = heldFrom(doc, joints);
    r.held->since = "graspd stopped in " + r.state + " with it (the state file)";
    return r;
  } catch (const std::exception& e) {
    return unreadable(e.what());
  }
}

}  // namespace graspd::service
