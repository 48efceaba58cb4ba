// graspd/object_pose samples checked and kept; see object_pose_inbox.hpp.
#include "dds/object_pose_inbox.hpp"

#include <cmath>
#include <cstdio>

#include "dds/message_bounds.hpp"
#include "dds/plan_message.hpp"
#include "logging/printable_text.hpp"
#include "planner_online/invalid_input.hpp"

namespace graspd::dds {

namespace {

using online::InvalidInput;

double length(const std::vector<double>& d, std::size_t i) {
  const std::string field = "dimensions[" + std::to_string(i) + "]";
  if (!std::isfinite(d[i]) || !(d[i] > 0.0)) throw InvalidInput(field, "expected a finite length > 0 m");
  return d[i];
}

config::ObjectDimensions dimensions(graspd::ObjectShape shape, const std::vector<double>& d) {
  const auto expect = [&](std::size_t n, const char* names) {
    if (d.size() != n)
      throw InvalidInput("dimensions", "expected " + std::to_string(n) + " values (" + names + "), got " + std::to_string(d.size()));
  };
  switch (shape) {
    case graspd::SHAPE_SPHERE: expect(1, "radius"); return config::SphereDimensions{length(d, 0)};
    case graspd::SHAPE_CYLINDER: expect(2, "radius, height"); return config::CylinderDimensions{length(d, 0), length(d, 1)};
    case graspd::SHAPE_BOX:
      expect(3, "x, y, z");
      return config::BoxDimensions{planner::Vector3(length(d, 0), length(d, 1), length(d, 2))};
    case graspd::SHAPE_ELLIPSOID:
      expect(3, "a, b, c");
      return config::EllipsoidDimensions{planner::Vector3(length(d, 0), length(d, 1), length(d, 2))};
  }
  throw InvalidInput("shape", "unknown shape " + std::to_string(static_cast<int>(shape)) +
                                  "; expected SHAPE_SPHERE, SHAPE_CYLINDER, SHAPE_BOX or SHAPE_ELLIPSOID");
}

}  // namespace

sequencer::ObservedObject observedObject(const graspd::ObjectPoseSample& s) {
  if (s.source().empty() || s.source().size() > ObjectPoseInbox::kSourceBytes)
    throw InvalidInput("source", "expected 1 … 64 bytes, got " + std::to_string(s.source().size()));
  if (!logging::isPrintableUtf8(s.source())) throw InvalidInput("source", "expected printable UTF-8 (no control characters)");
  sequencer::ObservedObject o;
  o.source = s.source();
  o.dimensions = dimensions(s.shape(), s.dimensions());
  o.pose = isometry(s.pose(), "pose");
  if (!std::isfinite(s.latency()) || !(s.latency() >= 0.0)) throw InvalidInput("latency", "expected a finite time ≥ 0 s");
  o.age = s.latency();
  return o;
}

std::string ObjectPoseInbox::offer(const graspd::ObjectPoseSample& sample, std::int64_t received_ns) {
  ++received_;
  received_ns_ = received_ns;
  newest_source_ = logging::printable(sample.source(), kSourceBytes);
  try {
    newest_ = observedObject(sample);
    newest_refusal_.clear();
    return "";
  } catch (const InvalidInput& e) {
    ++refused_;
    newest_.reset();
    newest_refusal_ = e.what();
    return newest_refusal_;
  }
}

double ObjectPoseInbox::newestAge(std::int64_t now_ns) const {
  if (received_ == 0) return -1.0;
  return (newest_ ? newest_->age : 0.0) + static_cast<double>(now_ns - received_ns_) * 1e-9;
}

sequencer::ObservedObject ObjectPoseInbox::observed(std::int64_t now_ns) const {
  const char* field = "options.pose_source";
  if (received_ == 0)
    throw InvalidInput(field, "POSE_FROM_TOPIC: graspd has received no graspd/object_pose sample since it started");
  const double since = static_cast<double>(now_ns - received_ns_) * 1e-9;
  if (!newest_)
    throw InvalidInput(field, "POSE_FROM_TOPIC: the newest graspd/object_pose sample (from \"" + newest_source_ +
                                  "\") was refused: " + newest_refusal_);
  sequencer::ObservedObject o = *newest_;
  o.age += since;
  if (!(o.age <= max_age_)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "POSE_FROM_TOPIC: the newest graspd/object_pose sample is %.3f s old (latency %.3f s + %.3f s at graspd), over dds.object_pose_max_age %.3f s",
                  o.age, newest_->age, since, max_age_);
    throw InvalidInput(field, std::string(text) + " (from \"" + newest_source_ + "\")");
  }
  return o;
}

}  // namespace graspd::dds
