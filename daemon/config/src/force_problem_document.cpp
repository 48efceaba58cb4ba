// Reading and writing the robust force problem document; see force_problem_document.hpp.
#include "config/force_problem_document.hpp"

#include "planner_online/invalid_input.hpp"

namespace graspd::config {

using online::FingerContact;
using online::InvalidInput;
using online::RobustForceProblem;
using online::Vector3;

namespace {

FingerContact parseContact(const Json& c, const std::string& path) {
  requireObject(c, path);
  rejectUnknownKeys(c, path, {"position", "normal", "jacobian", "torque_limits"});
  for (const char* key : {"position", "normal", "jacobian", "torque_limits"}) {
    if (!c.contains(key)) throw InvalidInput(path + "." + key, "is required");
  }
  FingerContact f;
  f.position = readVector3(c["position"], path + ".position");
  const Vector3 normal = readVector3(c["normal"], path + ".normal");
  if (!(normal.norm() > 1e-12))
    throw InvalidInput(path + ".normal", "must be a non-zero vector into the object");
  f.normal = normal.normalized();
  const Json& jac = requireArray(c["jacobian"], path + ".jacobian");
  if (jac.size() != 3) throw InvalidInput(path + ".jacobian", "must have 3 rows (row-major 3 × n)");
  const Json& limits = requireArray(c["torque_limits"], path + ".torque_limits");
  const std::size_t n = limits.size();
  f.jacobian.resize(3, static_cast<Eigen::Index>(n));
  for (int r = 0; r < 3; ++r) {
    const std::string row_path = path + ".jacobian[" + std::to_string(r) + "]";
    const Json& row = requireArray(jac[r], row_path);
    if (row.size() != n) {
      throw InvalidInput(
          row_path, "must have one entry per joint (" + std::to_string(n) + ", as torque_limits)");
    }
    for (std::size_t k = 0; k < n; ++k)
      f.jacobian(r, static_cast<Eigen::Index>(k)) = readNumber(row[k], row_path);
  }
  f.torque_limits.resize(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k)
    f.torque_limits[static_cast<Eigen::Index>(k)] = readNumber(limits[k], path + ".torque_limits");
  return f;
}

}  // namespace

RobustForceProblem parseForceProblem(const Json& document) {
  requireObject(document, "");
  rejectUnknownKeys(document, "",
                    {"description", "contacts", "center_of_mass", "wrenches", "friction",
                     "cone_edges", "contact_uncertainty", "curvature_radius"});
  for (const char* key : {"contacts", "wrenches", "friction"}) {
    if (!document.contains(key)) throw InvalidInput(key, "is required");
  }
  RobustForceProblem p;
  const Json& contacts = requireArray(document["contacts"], "contacts");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    p.contacts.push_back(parseContact(contacts[i], "contacts[" + std::to_string(i) + "]"));
  }
  if (document.contains("center_of_mass"))
    p.center_of_mass = readVector3(document["center_of_mass"], "center_of_mass");
  const Json& wrenches = requireArray(document["wrenches"], "wrenches");
  p.wrenches.resize(6, static_cast<Eigen::Index>(wrenches.size()));
  for (std::size_t l = 0; l < wrenches.size(); ++l) {
    p.wrenches.col(static_cast<Eigen::Index>(l)) =
        readVector6(wrenches[l], "wrenches[" + std::to_string(l) + "]");
  }
  p.friction = readNumber(document["friction"], "friction");
  if (document.contains("cone_edges"))
    p.cone_edges = readInteger(document["cone_edges"], "cone_edges");
  if (document.contains("contact_uncertainty")) {
    p.contact_uncertainty = readNumber(document["contact_uncertainty"], "contact_uncertainty");
  }
  if (document.contains("curvature_radius"))
    p.curvature_radius = readNumber(document["curvature_radius"], "curvature_radius");
  validateRobustForceProblem(p);
  return p;
}

Json forceProblemJson(const RobustForceProblem& p) {
  Json contacts = Json::array();
  for (const FingerContact& c : p.contacts) {
    Json rows = Json::array();
    for (int r = 0; r < 3; ++r) rows.push_back(vectorJson(c.jacobian.row(r).transpose()));
    contacts.push_back(Json{{"position", vectorJson(c.position)},
                            {"normal", vectorJson(c.normal)},
                            {"jacobian", rows},
                            {"torque_limits", vectorJson(c.torque_limits)}});
  }
  Json wrenches = Json::array();
  for (Eigen::Index l = 0; l < p.wrenches.cols(); ++l) wrenches.push_back(vectorJson(p.wrenches.col(l)));
  Json o{{"contacts", contacts},
         {"center_of_mass", vectorJson(p.center_of_mass)},
         {"wrenches", wrenches},
         {"friction", p.friction},
         {"cone_edges", p.cone_edges},
         {"contact_uncertainty", p.contact_uncertainty}};
  if (p.contact_uncertainty > 0.0) o["curvature_radius"] = p.curvature_radius;
  return o;
}

}  // namespace graspd::config
