// `graspctl analyze`: request parsing, the analysis, and the output document.
#include "analyze_command.hpp"

#include <istream>
#include <ostream>

#include "planner_online/invalid_input.hpp"

namespace graspd::graspctl {

using namespace graspd::planner;
using namespace graspd::config;

namespace {

std::vector<Contact> parseContacts(const Json& value) {
  requireArray(value, "contacts");
  std::vector<Contact> contacts;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string path = "contacts[" + std::to_string(i) + "]";
    const Json& c = requireObject(value[i], path);
    rejectUnknownKeys(c, path, {"position", "normal"});
    if (!c.contains("position"))
      throw InvalidInput(path + ".position", "is required ([x, y, z] in m)");
    if (!c.contains("normal"))
      throw InvalidInput(path + ".normal", "is required ([nx, ny, nz], into the object)");
    contacts.push_back({readVector3(c["position"], path + ".position"),
                        readVector3(c["normal"], path + ".normal")});
  }
  return contacts;
}

QSet parseQSet(const Json& value) {
  requireArray(value, "q_set");
  Matrix6X vertices(6, value.size());
  for (std::size_t k = 0; k < value.size(); ++k) {
    vertices.col(k) = readVector6(value[k], "q_set[" + std::to_string(k) + "]");
  }
  return QSet::fromVertices(vertices, "q_set");
}

}  // namespace

GraspAnalysisRequest parseAnalyzeRequest(const Json& document) {
  requireObject(document, "");
  rejectUnknownKeys(document, "",
                    {"description", "contacts", "friction", "cone_edges", "contact_model", "center",
                     "torque_scale", "edge_normalization", "q_set", "torsion", "resist"});
  if (document.contains("description"))
    readString(document["description"], "description");  // free text, ignored
  if (!document.contains("contacts"))
    throw InvalidInput("contacts", "is required (an array of {position, normal})");
  if (!document.contains("friction"))
    throw InvalidInput("friction", "is required (the friction coefficient μ > 0)");
  GraspAnalysisRequest request;
  request.contacts = parseContacts(document["contacts"]);
  WrenchSpaceOptions& ws = request.wrench_space;
  ws.friction = readNumber(document["friction"], "friction");
  if (document.contains("cone_edges"))
    ws.cone_edges = readInteger(document["cone_edges"], "cone_edges");
  if (document.contains("contact_model")) {
    ws.model =
        parseContactModel(readString(document["contact_model"], "contact_model"), "contact_model");
  }
  if (document.contains("center")) ws.center = readVector3(document["center"], "center");
  if (document.contains("torque_scale"))
    ws.torque_scale = readNumber(document["torque_scale"], "torque_scale");
  if (document.contains("edge_normalization")) {
    ws.normalization = parseEdgeNormalization(
        readString(document["edge_normalization"], "edge_normalization"), "edge_normalization");
  }
  if (document.contains("torsion")) ws.torsion = readNumber(document["torsion"], "torsion");
  if (document.contains("q_set")) request.q_set = parseQSet(document["q_set"]);
  if (document.contains("resist")) request.resist = readVector6(document["resist"], "resist");
  return request;
}

Json analysisToJson(const GraspAnalysisRequest& request, const GraspAnalysis& a,
                    const AnalyzeOutputOptions& options) {
  Json out;
  out["force_closure"] = a.force_closure;
  out["force_closure_checks"] = {{"rank_lp", a.verdicts.rank_lp},
                                 {"hull", a.verdicts.hull},
                                 {"q_distance", a.verdicts.q_distance}};
  out["epsilon"] = a.epsilon;
  out["volume"] = a.volume;
  out["q_distance"] = a.q_distance.value;
  out["q_distance_kind"] = a.q_distance.inside ? "minus" : "plus";
  out["q_distance_differentiability"] = std::string(toString(a.q_distance.differentiability));
  Json gradient = Json::array();
  for (int i = 0; i < a.wrenches.contact_count; ++i) {
    gradient.push_back(a.q_distance_gradient ? vectorJson(a.q_distance_gradient->col(i))
                                             : Json(nullptr));
  }
  out["q_distance_gradient"] = gradient;
  out["sigma_min_G"] = a.sigma_min_g;
  out["rank_G"] = a.rank_g;
  if (request.resist) {
    out["min_normal_force_sum"] =
        a.min_normal_force_sum ? Json(*a.min_normal_force_sum) : Json(nullptr);
  }
  out["hull_facets"] = a.hull_facets;
  out["hull_full_dimensional"] = a.hull_full_dimensional;
  // Every measure given as null says why it is not defined for this grasp.
  Json undefined = Json::object();
  if (!a.q_distance_gradient)
    undefined["q_distance_gradient"] =
        "d_Q is not differentiable here: " + std::string(toString(a.q_distance.differentiability));
  if (request.resist && !a.min_normal_force_sum)
    undefined["min_normal_force_sum"] = "no forces inside the contacts' cones balance `resist`";
  out["not_defined"] = undefined;
  out["torque_scale"] = a.wrenches.torque_scale;
  out["center"] = vectorJson(a.wrenches.center);
  out["contact_model"] = std::string(toString(request.wrench_space.model));
  out["friction"] = request.wrench_space.friction;
  out["cone_edges"] = request.wrench_space.cone_edges;
  out["edge_normalization"] = std::string(toString(request.wrench_space.normalization));
  if (options.include_wrenches) {
    Json wrenches = Json::array();
    for (int j = 0; j < a.wrenches.size(); ++j)
      wrenches.push_back(vectorJson(a.wrenches.wrenches.col(j)));
    out["primitive_wrenches"] = wrenches;
  }
  return out;
}

int runAnalyze(std::istream& in, std::ostream& out, std::ostream& err,
               const AnalyzeOutputOptions& options) {
  Json document;
  try {
    document = Json::parse(in);
  } catch (const Json::exception& e) {  // syntax errors and numbers out of double range
    err << "graspctl analyze: input: not valid JSON (" << e.what() << ")\n";
    return 1;
  }
  try {
    const GraspAnalysisRequest request = parseAnalyzeRequest(document);
    const GraspAnalysis analysis = analyzeGrasp(request);
    out << analysisToJson(request, analysis, options).dump(2) << '\n';
    return 0;
  } catch (const InvalidInput& e) {
    err << "graspctl analyze: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace graspd::graspctl
