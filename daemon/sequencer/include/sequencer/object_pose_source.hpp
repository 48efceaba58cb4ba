// Where a goal takes its object's pose from, and the object graspd last put down. A lab's object
// is never exactly where a goal file says: a put-down lands it a few millimetres from where it
// was taken (the opening hand, the last millimetre of the fall), and a goal that plans on its
// declared pose then closes on air or outside its contact regions. graspd knows better: it
// located the object from the measured contacts while it held it (object_position_fit.hpp), and
// where the hand set it down follows from that. Or a perception node says where it sees the
// object (graspd/object_pose, docs/dds.md): the DDS adapter checks each sample as it arrives and
// hands a goal the newest one that is fresh enough (ObservedObject); submit() moves the goal there.
//
// Frames and units: poses of {O} in the world {W}; m.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "config/plan_request.hpp"

namespace graspd::sequencer {

enum class ObjectPoseSource : std::uint8_t {
  Goal,         // the pose the goal declares (its object_spec.pose)
  LastPutDown,  // where graspd last put an object of the same shape and size down
  Topic,        // where a perception node saw it last (the goal's ObservedObject)
};
std::string_view toString(ObjectPoseSource source) noexcept;  // "goal", "last_put_down", "topic"

// An object graspd set down: where it rests, as located from the contacts before the hand let go.
struct RestingObject {
  std::string goal_id;                // the goal that put it down
  config::ObjectDimensions dimensions;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // {O} in {W}
};

// An object as a perception node saw it: its newest graspd/object_pose sample, checked (finite,
// unit quaternion, positive dimensions) and found fresh when the goal came.
struct ObservedObject {
  std::string source;                 // the node's name, as it sent it
  config::ObjectDimensions dimensions;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // {O} in {W}
  double age = 0.0;                   // s: the sample's latency plus its time at graspd when the goal came
};

// m: how far an observed object's dimensions may lie from the goal's and still be the goal's
// object. A perception node that fits a known model reports the model's own sizes; 1 mm is far
// under the difference between any two objects a lab grasps, and far over a float's rounding.
inline constexpr double kObservedDimensionTolerance = 0.001;

// Whether two objects are the same shape with the same dimensions within `tolerance` (m).
bool sameObject(const config::ObjectDimensions& a, const config::ObjectDimensions& b, double tolerance = 1e-4);

}  // namespace graspd::sequencer
