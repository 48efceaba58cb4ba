// Plan requests for random objects, as a new user would send them: each shape the planner
// models, sizes the hand can span, a random pose in front of the arm, μ from 0.3 to 0.8, and
// nothing else — every optimiser setting at its default. The property test of the planner and
// the reliability study (tests/planner_reliability_study.cpp) draw their batches from here.
//
// Units: m, kg; the document is the YAML/JSON request of docs/graspctl-plan.md.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "config/json_fields.hpp"

namespace graspd::testing {

// The shapes a batch cycles through, in order.
const std::vector<std::string>& plannedShapes();

// A request for `shape` held by the hand model at `hand_path` (an absolute path), drawn from
// `rng`: dimensions within the span of the fingers (sphere radii 3–4.5 cm, ellipsoid semi-axes
// 2.5–4.5 cm, cylinders of radius 2–3.5 cm and height 8–14 cm, boxes of 4–7 cm edges; the five
// DLR/HIT II fingertips cannot all reach round a sphere below about 2.8 cm radius), a uniformly
// random orientation, a position within 10 cm of (0.55, 0, 0.25) m, and a friction coefficient
// uniform in [0.3, 0.8].
config::Json randomPlanRequest(std::mt19937& rng, const std::string& hand_path,
                               const std::string& shape);

// One line that says what the request holds (shape, dimensions in mm, μ), for reports.
std::string describeRequest(const config::Json& request);

}  // namespace graspd::testing
