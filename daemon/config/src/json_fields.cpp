// Validated JSON field readers.
#include "config/json_fields.hpp"

#include <cmath>

#include "planner_online/invalid_input.hpp"

namespace graspd::config {

using online::InvalidInput;

std::string fieldPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

void rejectUnknownKeys(const Json& object, const std::string& path,
                       std::initializer_list<const char*> allowed) {
  for (const auto& item : object.items()) {
    bool known = false;
    for (const char* key : allowed) known = known || item.key() == key;
    if (!known) {
      std::string list;
      for (const char* key : allowed) list += (list.empty() ? "" : ", ") + std::string(key);
      throw InvalidInput(fieldPath(path, item.key()), "unknown key; expected one of: " + list);
    }
  }
}

const Json& requireObject(const Json& value, const std::string& path) {
  if (!value.is_object())
    throw InvalidInput(path.empty() ? "input" : path, "must be a JSON object");
  return value;
}

const Json& requireArray(const Json& value, const std::string& path) {
  if (!value.is_array()) throw InvalidInput(path, "must be a JSON array");
  return value;
}

double readNumber(const Json& value, const std::string& path) {
  if (!value.is_number()) throw InvalidInput(path, "must be a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) throw InvalidInput(path, "must be a finite number");
  return v;
}

int readInteger(const Json& value, const std::string& path) {
  if (!value.is_number_integer()) throw InvalidInput(path, "must be a whole number");
  return value.get<int>();
}

std::string readString(const Json& value, const std::string& path) {
  if (!value.is_string()) throw InvalidInput(path, "must be a string");
  return value.get<std::string>();
}

namespace {

template <int N>
Eigen::Matrix<double, N, 1> readVector(const Json& value, const std::string& path) {
  if (!value.is_array() || value.size() != N) {
    throw InvalidInput(path, "must be an array of " + std::to_string(N) + " numbers");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    const Json& x = value[i];
    if (!x.is_number())
      throw InvalidInput(path, "must be an array of " + std::to_string(N) + " numbers");
    v[i] = x.get<double>();
    if (!std::isfinite(v[i])) throw InvalidInput(path, "must contain finite numbers only");
  }
  return v;
}

}  // namespace

Json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return {{"position", vectorJson(pose.translation())}, {"orientation", Json::array({q.w(), q.x(), q.y(), q.z()})}};
}

online::Vector3 readVector3(const Json& value, const std::string& path) {
  return readVector<3>(value, path);
}
online::Vector6 readVector6(const Json& value, const std::string& path) {
  return readVector<6>(value, path);
}

}  // namespace graspd::config
