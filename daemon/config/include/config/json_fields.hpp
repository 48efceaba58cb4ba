// Typed, validated reads from nlohmann::json for graspd documents (configuration and requests).
//
// Every reader throws online::InvalidInput naming the full field path ("contacts[1].normal")
// and the expectation, so a bad document fails with one clear line.
#pragma once

#include <initializer_list>
#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "planner_online/wrench_types.hpp"

namespace graspd::config {

using Json = nlohmann::ordered_json;  // keeps keys in the documented order

// Rejects keys of `object` not in `allowed` (catches typos such as "fricton").
void rejectUnknownKeys(const Json& object, const std::string& path,
                       std::initializer_list<const char*> allowed);

const Json& requireObject(const Json& value, const std::string& path);
const Json& requireArray(const Json& value, const std::string& path);
double readNumber(const Json& value, const std::string& path);
int readInteger(const Json& value, const std::string& path);
std::string readString(const Json& value, const std::string& path);
online::Vector3 readVector3(const Json& value, const std::string& path);
online::Vector6 readVector6(const Json& value, const std::string& path);

// [v0, v1, …] of an Eigen vector.
Json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& v);
// {"position": [x, y, z], "orientation": [w, x, y, z]}, as a request's object.pose (m; unit quaternion).
Json poseJson(const Eigen::Isometry3d& pose);

// Field helpers: `parent[key]` with the path "prefix.key" (or "key" at the top level).
std::string fieldPath(const std::string& parent, const std::string& key);

}  // namespace graspd::config
