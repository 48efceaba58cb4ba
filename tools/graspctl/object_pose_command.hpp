// graspctl object-pose: says where the object is on graspd/object_pose, as a perception node
// would (docs/dds.md, "Where the object is"): the object of a goal file (its shape, dimensions and
// pose), or that object moved (--position, --yaw), written at --rate for --duration. A goal sent
// with `graspctl goal --object-pose topic` then grasps it there. For trying the topic without a
// camera, and for a lab whose object's pose is measured by hand.
//
// Units: m, s, Hz; --yaw in degrees (the command line's edge), a turn about the world's z axis.
// Exit status: 0 every sample written; 1 a bad file or option; 4 graspd's reader did not match
// within --connect-timeout; 130 interrupted before the first sample.
#pragma once

#include <array>
#include <iosfwd>
#include <optional>
#include <string>

#include "daemon_client.hpp"

namespace graspd::graspctl {

struct ObjectPoseOptions {
  std::optional<std::array<double, 3>> position;  // m, {W}: instead of the file's
  double yaw_deg = 0.0;        // °, about the world's z, after the file's orientation
  double rate = 10.0;          // Hz
  double duration = 0.0;       // s; 0: until Ctrl-C
  double latency = 0.0;        // s, the sample's latency field
  std::string source = "graspctl";
};

int runObjectPose(const std::string& path, const ClientOptions& client, const ObjectPoseOptions& options, std::ostream& out,
                  std::ostream& err);

}  // namespace graspd::graspctl
