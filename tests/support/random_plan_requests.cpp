// Random plan requests; see random_plan_requests.hpp.
#include "support/random_plan_requests.hpp"

#include <cstdio>

#include <Eigen/Geometry>

namespace graspd::testing {

namespace {

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

config::Json dimensionsFor(std::mt19937& rng, const std::string& shape) {
  if (shape == "sphere") return {{"radius", uniform(rng, 0.03, 0.045)}};
  if (shape == "cylinder")
    return {{"radius", uniform(rng, 0.02, 0.035)}, {"height", uniform(rng, 0.08, 0.14)}};
  if (shape == "box")
    return {
        {"size", {uniform(rng, 0.04, 0.07), uniform(rng, 0.04, 0.07), uniform(rng, 0.04, 0.07)}}};
  return {{"semi_axes",
           {uniform(rng, 0.025, 0.045), uniform(rng, 0.025, 0.045), uniform(rng, 0.025, 0.045)}}};
}

}  // namespace

const std::vector<std::string>& plannedShapes() {
  static const std::vector<std::string> shapes{"sphere", "cylinder", "box", "ellipsoid"};
  return shapes;
}

config::Json randomPlanRequest(std::mt19937& rng, const std::string& hand_path,
                               const std::string& shape) {
  const config::Json dimensions = dimensionsFor(rng, shape);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  const double x = 0.55 + uniform(rng, -0.1, 0.1), y = uniform(rng, -0.1, 0.1),
               z = 0.25 + uniform(rng, -0.1, 0.1);
  return {{"hand", hand_path},
          {"object",
           {{"shape", shape},
            {"dimensions", dimensions},
            {"pose", {{"position", {x, y, z}}, {"orientation", {q.w(), q.x(), q.y(), q.z()}}}}}},
          {"friction", uniform(rng, 0.3, 0.8)}};
}

std::string describeRequest(const config::Json& request) {
  const config::Json& o = request["object"];
  std::string text = o["shape"].get<std::string>() + " (";
  bool first = true;
  for (auto it = o["dimensions"].begin(); it != o["dimensions"].end(); ++it) {
    const auto add = [&](double metres) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%s%.1f", first ? "" : " ", 1000 * metres);
      text += buffer;
      first = false;
    };
    if (it.value().is_array()) {
      for (const auto& v : it.value()) add(v.get<double>());
    } else {
      add(it.value().get<double>());
    }
  }
  char mu[32];
  std::snprintf(mu, sizeof mu, " mm), mu %.2f", request["friction"].get<double>());
  return text + mu;
}

}  // namespace graspd::testing
