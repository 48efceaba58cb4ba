// RunPlot: a grasp as it ran, drawn from graspd's status stream — one SVG with, over time (s from
// the first status): each finger's normal force (N, the force the worker asked of it), the
// measured joint torques (N·m), the contact flags, and the loop's wake latency (µs, p99 and max
// since start), under bands that name the sequencer's states. People look at a grasp.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "graspd.h"

namespace graspd::graspctl {

class RunPlot {
 public:
  void add(const graspd::GraspStatus& status);  // statuses in the order received
  bool empty() const { return samples_.empty(); }
  void writeSvg(std::ostream& out, const std::string& title) const;

 private:
  struct Sample {
    double t = 0.0;  // s
    std::string state;
    std::vector<double> normal_force, torque;
    std::vector<bool> contact;
    double latency_p99 = 0.0, latency_max = 0.0;  // µs
  };
  struct Page;
  std::vector<Sample> samples_;
  std::vector<std::string> fingers_;
  std::int64_t first_ns_ = 0;
};

}  // namespace graspd::graspctl
