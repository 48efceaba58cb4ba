// Where a goal takes its object's pose from, and the object graspd last put down. A lab's object
// is never exactly where a goal file says: a put-down lands it a few millimetres from where it
// was taken (the opening hand, the last millimetre of the fall), and a goal that plans on its
// declared pose then closes on air or outside its contact regions. graspd knows better: it
// located the object from the measured contacts while it held it (object_position_fit.hpp), and
// where the hand set it down follows from that.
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
};
std::string_view toString(ObjectPoseSource source) noexcept;  // "goal", "last_put_down"

// An object graspd set down: where it rests, as located from the contacts before the hand let go.
struct RestingObject {
  std::string goal_id;                // the goal that put it down
  config::ObjectDimensions dimensions;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // {O} in {W}
};

// Whether two objects are the same shape with the same dimensions within `tolerance` (m).
bool sameObject(const config::ObjectDimensions& a, const config::ObjectDimensions& b, double tolerance = 1e-4);

}  // namespace graspd::sequencer
