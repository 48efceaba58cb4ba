// Parsing and validating plan requests; see config/plan_request.hpp and docs/graspctl-plan.md.
#include "config/plan_request.hpp"

#include <cmath>
#include <filesystem>

#include "config/document_file.hpp"
#include "config/table_plane.hpp"
#include "planner/closing_posture.hpp"
#include "planner/deviated_quality.hpp"
#include "planner/fingertip_contact.hpp"
#include "planner_online/degrees.hpp"
#include "planner_online/external_wrench_set.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::config {

using namespace graspd::planner;

namespace {

double positive(const Json& parent, const char* key, const std::string& path) {
  const std::string field = fieldPath(path, key);
  if (!parent.contains(key)) throw InvalidInput(field, "is required");
  const double v = readNumber(parent[key], field);
  if (!(std::isfinite(v) && v > 0.0)) throw InvalidInput(field, "must be a finite number > 0");
  return v;
}

double numberOr(const Json& parent, const char* key, const std::string& path, double fallback) {
  return parent.contains(key) ? readNumber(parent[key], fieldPath(path, key)) : fallback;
}

Vector3 positiveVector(const Json& parent, const char* key, const std::string& path) {
  const std::string field = fieldPath(path, key);
  if (!parent.contains(key)) throw InvalidInput(field, "is required");
  const Vector3 v = readVector3(parent[key], field);
  if (!(v.minCoeff() > 0.0)) throw InvalidInput(field, "every entry must be > 0 (m)");
  return v;
}

ObjectDimensions parseDimensions(const std::string& shape, const Json& d) {
  const std::string p = "object.dimensions";
  if (shape == "sphere") {
    rejectUnknownKeys(d, p, {"radius"});
    return SphereDimensions{positive(d, "radius", p)};
  }
  if (shape == "cylinder") {
    rejectUnknownKeys(d, p, {"radius", "height"});
    const double radius = positive(d, "radius", p);
    return CylinderDimensions{radius, positive(d, "height", p)};
  }
  if (shape == "box") {
    rejectUnknownKeys(d, p, {"size"});
    return BoxDimensions{positiveVector(d, "size", p)};
  }
  if (shape == "ellipsoid") {
    rejectUnknownKeys(d, p, {"semi_axes"});
    return EllipsoidDimensions{positiveVector(d, "semi_axes", p)};
  }
  throw InvalidInput("object.shape",
                     "must be sphere, cylinder, box or ellipsoid, got \"" + shape + "\"");
}

std::shared_ptr<ObjectShape> makeShape(const ObjectDimensions& dimensions) {
  struct Maker {
    std::shared_ptr<ObjectShape> operator()(const SphereDimensions& d) const {
      return makeSphere(d.radius);
    }
    std::shared_ptr<ObjectShape> operator()(const CylinderDimensions& d) const {
      return makeCylinder(d.radius, d.height);
    }
    std::shared_ptr<ObjectShape> operator()(const BoxDimensions& d) const {
      return makeBox(0.5 * d.size);
    }
    std::shared_ptr<ObjectShape> operator()(const EllipsoidDimensions& d) const {
      return makeEllipsoid(d.semi_axes);
    }
  };
  return std::visit(Maker{}, dimensions);
}

Eigen::Isometry3d parsePose(const Json& pose_json) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Json& pose_object = requireObject(pose_json, "object.pose");
  rejectUnknownKeys(pose_object, "object.pose", {"position", "orientation"});
  if (pose_object.contains("position"))
    pose.translation() = readVector3(pose_object["position"], "object.pose.position");
  if (pose_object.contains("orientation")) {
    const Json& q = requireArray(pose_object["orientation"], "object.pose.orientation");
    if (q.size() != 4) throw InvalidInput("object.pose.orientation", "must be [w, x, y, z]");
    Eigen::Quaterniond quat(
        readNumber(q[0], "object.pose.orientation"), readNumber(q[1], "object.pose.orientation"),
        readNumber(q[2], "object.pose.orientation"), readNumber(q[3], "object.pose.orientation"));
    if (!(quat.norm() > 1e-9))
      throw InvalidInput("object.pose.orientation", "must be a non-zero quaternion");
    pose.linear() = quat.normalized().toRotationMatrix();
  }
  return pose;
}

std::vector<Vector3> parseGravityStates(const Json& t) {
  std::vector<Vector3> states;
  if (t.contains("gravity_states")) {
    const Json& list = requireArray(t["gravity_states"], "task.gravity_states");
    for (std::size_t k = 0; k < list.size(); ++k)
      states.push_back(readVector3(list[k], "task.gravity_states[" + std::to_string(k) + "]"));
    return states;
  }
  // The seed's form (§7.3.1): the object turned about an axis of {O} through a list of angles.
  for (const char* key : {"gravity", "rotation_axis", "rotation_deg"}) {
    if (!t.contains(key))
      throw InvalidInput("task." + std::string(key),
                         "is required (or give the states as task.gravity_states)");
  }
  const Vector3 g = readVector3(t["gravity"], "task.gravity");
  const Vector3 axis = readVector3(t["rotation_axis"], "task.rotation_axis");
  if (!(axis.norm() > 1e-12)) throw InvalidInput("task.rotation_axis", "must be non-zero");
  const Json& angles = requireArray(t["rotation_deg"], "task.rotation_deg");
  for (std::size_t k = 0; k < angles.size(); ++k) {
    const double a = readNumber(angles[k], "task.rotation_deg[" + std::to_string(k) + "]") * online::kRadiansPerDegree;
    // The object turns by a; gravity, fixed in the world, turns by −a in {O}.
    states.push_back(Eigen::AngleAxisd(-a, axis.normalized()) * g);
  }
  return states;
}

TaskRequest parseTask(const Json& t, double torque_scale) {
  requireObject(t, "task");
  rejectUnknownKeys(t, "task",
                    {"description", "mass", "gravity_states", "gravity", "rotation_axis",
                     "rotation_deg", "center_of_mass_uncertainty", "grasp_force", "q_padding",
                     "torque_margin", "contact_uncertainty"});
  TaskRequest task;
  task.mass = positive(t, "mass", "task");
  task.gravity = parseGravityStates(t);
  if (task.gravity.empty()) throw InvalidInput("task", "needs at least one state");
  task.center_of_mass_uncertainty = numberOr(t, "center_of_mass_uncertainty", "task", 0.0);
  if (!(task.center_of_mass_uncertainty >= 0.0))
    throw InvalidInput("task.center_of_mass_uncertainty", "must be ≥ 0 (m)");
  // The wrenches are linear in the centre-of-mass offset, so the box's corners span them all.
  // The box is the seed's whole cube, not capped at the object as graspd's online force problem
  // caps it (worker/held_grasp_forces.hpp): here it only scales the Q of the Q-distance, where a
  // larger set asks for a more robust grasp and costs no feasibility.
  const Matrix6X external =
      weightWrenches(task.mass, task.gravity,
                     centerOfMassSamples(task.center_of_mass_uncertainty,
                                         task.center_of_mass_uncertainty > 0.0 ? 2 : 1));
  task.set = taskWrenchSet(external, torque_scale, positive(t, "grasp_force", "task"),
                           numberOr(t, "q_padding", "task", 0.1));
  if (t.contains("torque_margin")) {
    task.torque_margin = readNumber(t["torque_margin"], "task.torque_margin");
    if (!(*task.torque_margin > 0.0 && *task.torque_margin <= 1.0))
      throw InvalidInput("task.torque_margin", "must be a fraction of the torque limits > 0 and ≤ 1");
  }
  task.contact_uncertainty = numberOr(t, "contact_uncertainty", "task", 0.0);
  if (!(task.contact_uncertainty >= 0.0 && task.contact_uncertainty <= 0.01))
    throw InvalidInput("task.contact_uncertainty", "must be ≥ 0 and ≤ 0.01 (m)");
  if (t.contains("contact_uncertainty") && !task.torque_margin)
    throw InvalidInput("task.contact_uncertainty", "is the force check's: it needs task.torque_margin");
  return task;
}

std::string resolveHand(const Json& doc, const std::string& base_dir) {
  if (!doc.contains("hand")) throw InvalidInput("hand", "is required (a hand model file)");
  const std::string given = readString(doc["hand"], "hand");
  std::filesystem::path path(given);
  if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
  if (!std::filesystem::is_regular_file(path))
    throw InvalidInput("hand", "no hand model at \"" + given + "\" (looked for " +
                                   path.lexically_normal().string() + ")");
  return path.lexically_normal().string();
}

void parseUncertainty(const Json& doc, PlanRequest& r) {
  r.joint_error = 1.5 * online::kRadiansPerDegree;
  r.settings.problem.deviated_points = 4;
  std::optional<double> radius;
  if (doc.contains("uncertainty")) {
    const Json& u = requireObject(doc["uncertainty"], "uncertainty");
    rejectUnknownKeys(
        u, "uncertainty",
        {"joint_error_deg", "deviation_radius", "deviated_points", "friction_reduction"});
    r.joint_error = numberOr(u, "joint_error_deg", "uncertainty", 1.5) * online::kRadiansPerDegree;
    if (!(r.joint_error >= 0.0)) throw InvalidInput("uncertainty.joint_error_deg", "must be ≥ 0");
    if (u.contains("deviation_radius")) {
      radius = readNumber(u["deviation_radius"], "uncertainty.deviation_radius");
      if (!(*radius >= 0.0)) throw InvalidInput("uncertainty.deviation_radius", "must be ≥ 0 (m)");
    }
    if (u.contains("deviated_points")) {
      r.settings.problem.deviated_points =
          readInteger(u["deviated_points"], "uncertainty.deviated_points");
      if (r.settings.problem.deviated_points < 1)
        throw InvalidInput("uncertainty.deviated_points", "must be ≥ 1");
    }
    r.friction_reduction = numberOr(u, "friction_reduction", "uncertainty", 1.0);
    if (!(r.friction_reduction >= 1.0))
      throw InvalidInput("uncertainty.friction_reduction", "must be ≥ 1 (μ/k)");
  }
  if (radius) {
    r.settings.problem.deviation_radius = *radius;
    r.deviation_source = DeviationSource::Given;
    return;
  }
  // The seed's way (§5.3): the largest fingertip displacement the joint error can cause, here
  // at mid-range joints of every finger.
  double largest = 0.0;
  for (int f = 0; f < r.hand.model.fingerCount(); ++f) {
    FingerKinematics chain(r.hand.model.fingers[f]);
    const Eigen::VectorXd q = 0.5 * (r.hand.model.lower[f] + r.hand.model.upper[f]);
    updateChecked(chain, q, "hand");
    Eigen::Matrix3Xd j(3, chain.actuatedCount());
    chain.tipJacobian(j);
    largest = std::max(largest, contactDeviationRadius(j, r.joint_error));
  }
  r.settings.problem.deviation_radius = largest;
  r.deviation_source = DeviationSource::JointError;
}

// `fingertips.pad_tilt_max_deg`: the tactile pads face their contacts (posture_problem.hpp,
// PadTilt). The pad's normal comes from the hand's fingertip cloud, so a hand without one
// cannot be asked.
void parseFingertips(const Json& doc, PlanRequest& r) {
  if (!doc.contains("fingertips")) return;
  const Json& f = requireObject(doc["fingertips"], "fingertips");
  rejectUnknownKeys(f, "fingertips", {"pad_tilt_max_deg", "contact_radius"});
  if (f.contains("contact_radius") && !f.contains("pad_tilt_max_deg"))
    throw InvalidInput("fingertips.contact_radius", "is the pad's sphere: it needs fingertips.pad_tilt_max_deg");
  if (!f.contains("pad_tilt_max_deg")) return;
  const double tilt = readNumber(f["pad_tilt_max_deg"], "fingertips.pad_tilt_max_deg");
  if (!(tilt > 0.0 && tilt <= 180.0))
    throw InvalidInput("fingertips.pad_tilt_max_deg", "must be an angle > 0 and ≤ 180 (degrees)");
  for (std::size_t k = 0; k < r.hand.model.fingers.size(); ++k)
    if (r.hand.model.fingers[k].pad_normal.isZero())
      throw InvalidInput("fingertips.pad_tilt_max_deg", "the hand (" + r.hand_path + ") has no fingertip_cloud with nodes at finger " +
                                                            r.hand.model.finger_names[k] + "'s tip: its pad's normal is unknown");
  planner::PadTilt pad;
  pad.max_tilt = tilt * online::kRadiansPerDegree;
  pad.contact_radius = numberOr(f, "contact_radius", "fingertips", 0.0);
  planner::requireContactRadius(pad.contact_radius, "fingertips.contact_radius");
  r.settings.problem.pad_tilt = pad;
}

// `links.clearance`: the hand's links and palm keep this far off the object (posture_problem.hpp,
// solid_clearance).
void parseLinks(const Json& doc, PlanRequest& r) {
  if (!doc.contains("links")) return;
  const Json& l = requireObject(doc["links"], "links");
  rejectUnknownKeys(l, "links", {"clearance"});
  const double clearance = numberOr(l, "clearance", "links", 0.0);
  if (!(clearance >= 0.0 && clearance <= 0.02)) throw InvalidInput("links.clearance", "must be ≥ 0 and ≤ 0.02 (m)");
  r.settings.problem.solid_clearance = clearance;
}

void parseWeights(const Json& doc, PlanRequest& r) {
  if (!doc.contains("weights")) return;
  const Json& w = requireObject(doc["weights"], "weights");
  rejectUnknownKeys(w, "weights", {"compatibility", "d_prime", "fingers"});
  auto& p = r.settings.problem;
  p.weight_compatibility = numberOr(w, "compatibility", "weights", 1.0);
  p.weight_d_prime = numberOr(w, "d_prime", "weights", 0.0);
  if (!(p.weight_compatibility > 0.0)) throw InvalidInput("weights.compatibility", "must be > 0");
  if (!(p.weight_d_prime >= 0.0)) throw InvalidInput("weights.d_prime", "must be ≥ 0");
  if (w.contains("fingers")) {
    const Json& fingers = requireObject(w["fingers"], "weights.fingers");
    p.finger_weights.assign(r.hand.model.fingerCount(), 1.0);
    for (auto it = fingers.begin(); it != fingers.end(); ++it) {
      const int f = r.hand.model.fingerIndex(it.key());
      if (f < 0)
        throw InvalidInput("weights.fingers." + it.key(), "is not one of the hand's fingers");
      p.finger_weights[f] = readNumber(it.value(), "weights.fingers." + it.key());
      if (!(p.finger_weights[f] > 0.0))
        throw InvalidInput("weights.fingers." + it.key(), "must be > 0");
    }
  }
}

void parseOptimizer(const Json& doc, PlanRequest& r) {
  if (!doc.contains("optimizer")) return;
  const Json& o = requireObject(doc["optimizer"], "optimizer");
  rejectUnknownKeys(
      o, "optimizer",
      {"starts", "seed", "stage1_evaluations", "stage2_evaluations", "stage2_attempts", "rounds",
       "time_budget_s", "threads", "objective", "margin_search_steps", "stage2",
       "force_closure_margin", "d_prime_margin", "compatibility_damping"});
  auto& s = r.settings;
  auto count = [&](const char* key, int& target, int minimum) {
    if (!o.contains(key)) return;
    target = readInteger(o[key], fieldPath("optimizer", key));
    if (target < minimum)
      throw InvalidInput(fieldPath("optimizer", key), "must be ≥ " + std::to_string(minimum));
  };
  count("starts", s.starts, 1);
  count("stage1_evaluations", s.stage1_evaluations, 1);
  count("stage2_evaluations", s.stage2_evaluations, 1);
  count("stage2_attempts", s.stage2_attempts, 1);
  count("margin_search_steps", s.margin_search_steps, 0);
  count("rounds", s.rounds, 1);
  count("threads", s.threads, 0);
  if (o.contains("time_budget_s")) {
    s.time_budget = readNumber(o["time_budget_s"], "optimizer.time_budget_s");
    if (!(std::isfinite(s.time_budget) && s.time_budget > 0.0))
      throw InvalidInput("optimizer.time_budget_s", "must be a finite number of seconds > 0");
  }
  if (o.contains("seed")) {
    const int seed = readInteger(o["seed"], "optimizer.seed");
    if (seed < 0) throw InvalidInput("optimizer.seed", "must be ≥ 0");
    s.rng_seed = static_cast<std::uint64_t>(seed);
  }
  if (o.contains("objective")) {
    const std::string objective = readString(o["objective"], "optimizer.objective");
    if (objective == "compatibility") {
      s.objective = Stage2Objective::Compatibility;
    } else if (objective == "margin") {
      s.objective = Stage2Objective::Margin;
    } else {
      throw InvalidInput("optimizer.objective",
                         "must be \"compatibility\" or \"margin\", got \"" + objective + "\"");
    }
  }
  if (o.contains("stage2")) {
    if (!o["stage2"].is_boolean()) throw InvalidInput("optimizer.stage2", "must be true or false");
    s.run_stage2 = o["stage2"].get<bool>();
  }
  auto& p = s.problem;
  p.force_closure_margin = numberOr(o, "force_closure_margin", "optimizer", p.force_closure_margin);
  p.d_prime_margin = numberOr(o, "d_prime_margin", "optimizer", p.d_prime_margin);
  p.compatibility_damping =
      numberOr(o, "compatibility_damping", "optimizer", p.compatibility_damping);
  if (!(p.force_closure_margin >= 0.0))
    throw InvalidInput("optimizer.force_closure_margin", "must be ≥ 0");
  if (!(p.d_prime_margin > 0.0)) throw InvalidInput("optimizer.d_prime_margin", "must be > 0");
}

void checkReach(const Json& doc, PlanRequest& r) {
  if (doc.contains("workspace")) {
    const Json& w = requireObject(doc["workspace"], "workspace");
    rejectUnknownKeys(w, "workspace", {"center", "radius", "table_height", "table_clearance"});
    if (w.contains("center")) r.workspace_center = readVector3(w["center"], "workspace.center");
    if (w.contains("radius")) r.workspace_radius = positive(w, "radius", "workspace");
    if (w.contains("table_clearance")) {
      if (!w.contains("table_height")) throw InvalidInput("workspace.table_clearance", "needs workspace.table_height");
      r.table_clearance = readNumber(w["table_clearance"], "workspace.table_clearance");
    }
    if (w.contains("table_height")) {
      r.table_height = readNumber(w["table_height"], "workspace.table_height");
      r.settings.problem.support = tablePlane(r.object, *r.table_height, r.table_clearance, "workspace.table_height");
    }
  }
  checkObjectInReach(r, "object.pose.position");
}

}  // namespace

void checkObjectInReach(const PlanRequest& r, const std::string& field) {
  const double reach = r.workspace_radius + handReach(r.hand.model);
  const double distance = (r.object.pose.translation() - r.workspace_center).norm();
  if (distance - r.object.model->boundingRadius() > reach) {
    throw InvalidInput(field, "the object is out of reach: its surface is " +
                                  std::to_string(distance - r.object.model->boundingRadius()) +
                                  " m from the workspace centre, the wrist reaches " +
                                  std::to_string(r.workspace_radius) + " m and the fingers " +
                                  std::to_string(handReach(r.hand.model)) + " m beyond");
  }
}

PlanRequest parsePlanRequest(const Json& doc, const std::string& base_dir, const LoadedHand& loaded) {
  requireObject(doc, "request");
  rejectUnknownKeys(doc, "",
                    {"description", "hand", "object", "friction", "cone_edges", "torque_scale",
                     "uncertainty", "task", "weights", "seed", "optimizer", "workspace", "fingertips",
                     "links"});
  PlanRequest r;
  r.hand_path = resolveHand(doc, base_dir);
  std::error_code ec;
  const bool known = loaded.config != nullptr && std::filesystem::equivalent(r.hand_path, loaded.path, ec);
  r.hand = known ? *loaded.config : loadHandConfig(r.hand_path);
  if (!doc.contains("object")) throw InvalidInput("object", "is required");
  r.object = parseObjectRequest(doc["object"]);
  auto& wrench = r.settings.problem.wrench;
  wrench.model = ContactModel::HardFinger;
  if (!doc.contains("friction")) throw InvalidInput("friction", "is required");
  wrench.friction = readNumber(doc["friction"], "friction");
  if (!(std::isfinite(wrench.friction) && wrench.friction > 0.0))
    throw InvalidInput("friction", "must be a finite friction coefficient > 0");
  wrench.cone_edges = doc.contains("cone_edges") ? readInteger(doc["cone_edges"], "cone_edges") : 8;
  if (wrench.cone_edges < 3) throw InvalidInput("cone_edges", "must be ≥ 3");
  wrench.torque_scale = doc.contains("torque_scale") ? positive(doc, "torque_scale", "")
                                                     : r.object.model->boundingRadius();
  parseUncertainty(doc, r);
  parseFingertips(doc, r);
  parseLinks(doc, r);
  parseWeights(doc, r);
  parseOptimizer(doc, r);
  if (doc.contains("seed")) {
    // The short form of optimizer.seed; both at once would be ambiguous.
    if (doc.contains("optimizer") && doc["optimizer"].contains("seed"))
      throw InvalidInput("seed", "is given twice (also as optimizer.seed)");
    const int seed = readInteger(doc["seed"], "seed");
    if (seed < 0) throw InvalidInput("seed", "must be ≥ 0");
    r.settings.rng_seed = static_cast<std::uint64_t>(seed);
  }
  if (doc.contains("task")) {
    r.task = parseTask(doc["task"], *wrench.torque_scale);
    r.settings.problem.q = r.task->set.q;
    r.settings.problem.task = r.task->set.wrenches;
    if (r.task->torque_margin) {
      std::vector<double> limits = jointTorqueLimits(r.hand);
      for (double& limit : limits) limit *= *r.task->torque_margin;
      r.settings.problem.held_forces = heldForcesFor(*r.task, std::move(limits), r.task->contact_uncertainty);
    }
  }
  checkReach(doc, r);
  return r;
}

planner::HeldForces heldForcesFor(const TaskRequest& task, std::vector<double> torque_limits, double contact_uncertainty) {
  planner::HeldForces held;
  held.gravity = task.gravity;
  held.mass = task.mass;
  held.center_of_mass_uncertainty = task.center_of_mass_uncertainty;
  held.contact_uncertainty = contact_uncertainty;
  held.torque_limits = std::move(torque_limits);
  return held;
}

PlanRequest readPlanRequest(const std::string& path) {
  const Json doc = readDocumentFile(path);
  return parsePlanRequest(doc, std::filesystem::path(path).parent_path().string());
}

PlanRequest parsePlanRequestText(const std::string& text, const std::string& source,
                                 const std::string& base_dir, const LoadedHand& loaded) {
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool json = first != std::string::npos && text[first] == '{';
  return parsePlanRequest(json ? parseJson(text, source) : parseYaml(text, source), base_dir, loaded);
}

ObjectRequest parseObjectRequest(const Json& o) {
  requireObject(o, "object");
  rejectUnknownKeys(o, "object", {"shape", "dimensions", "pose"});
  if (!o.contains("shape")) throw InvalidInput("object.shape", "is required");
  const std::string shape = readString(o["shape"], "object.shape");
  if (!o.contains("dimensions")) throw InvalidInput("object.dimensions", "is required");
  ObjectRequest out;
  out.dimensions = parseDimensions(shape, requireObject(o["dimensions"], "object.dimensions"));
  out.model = makeShape(out.dimensions);
  if (o.contains("pose")) out.pose = parsePose(o["pose"]);
  return out;
}

std::string_view shapeName(const ObjectDimensions& dimensions) {
  struct Name {
    std::string_view operator()(const SphereDimensions&) const { return "sphere"; }
    std::string_view operator()(const CylinderDimensions&) const { return "cylinder"; }
    std::string_view operator()(const BoxDimensions&) const { return "box"; }
    std::string_view operator()(const EllipsoidDimensions&) const { return "ellipsoid"; }
  };
  return std::visit(Name{}, dimensions);
}

Json dimensionsJson(const ObjectDimensions& dimensions) {
  struct Writer {
    Json operator()(const SphereDimensions& d) const { return Json{{"radius", d.radius}}; }
    Json operator()(const CylinderDimensions& d) const {
      return Json{{"radius", d.radius}, {"height", d.height}};
    }
    Json operator()(const BoxDimensions& d) const { return Json{{"size", vectorJson(d.size)}}; }
    Json operator()(const EllipsoidDimensions& d) const {
      return Json{{"semi_axes", vectorJson(d.semi_axes)}};
    }
  };
  return std::visit(Writer{}, dimensions);
}

std::string_view toString(DeviationSource source) {
  return source == DeviationSource::Given ? "given" : "joint_error";
}

}  // namespace graspd::config
