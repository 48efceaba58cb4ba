// Where a goal's object pose comes from; see object_pose_source.hpp.
#include "sequencer/object_pose_source.hpp"

#include <cmath>
#include <vector>

namespace graspd::sequencer {

std::string_view toString(ObjectPoseSource source) noexcept {
  switch (source) {
    case ObjectPoseSource::Goal: return "goal";
    case ObjectPoseSource::LastPutDown: return "last_put_down";
    case ObjectPoseSource::Topic: return "topic";
  }
  return "?";
}

namespace {

std::vector<double> lengths(const config::ObjectDimensions& d) {
  struct Lengths {
    std::vector<double> operator()(const config::SphereDimensions& s) const { return {s.radius}; }
    std::vector<double> operator()(const config::CylinderDimensions& c) const { return {c.radius, c.height}; }
    std::vector<double> operator()(const config::BoxDimensions& b) const { return {b.size.x(), b.size.y(), b.size.z()}; }
    std::vector<double> operator()(const config::EllipsoidDimensions& e) const {
      return {e.semi_axes.x(), e.semi_axes.y(), e.semi_axes.z()};
    }
  };
  return std::visit(Lengths{}, d);
}

}  // namespace

bool sameObject(const config::ObjectDimensions& a, const config::ObjectDimensions& b, double tolerance) {
  if (a.index() != b.index()) return false;
  const std::vector<double> la = lengths(a), lb = lengths(b);
  for (std::size_t i = 0; i < la.size(); ++i)
    if (!(std::abs(la[i] - lb[i]) <= tolerance)) return false;
  return true;
}

}  // namespace graspd::sequencer
