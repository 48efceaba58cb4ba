// ApproachPlanner: how the hand comes to the planned grasp without knocking the object over —
// the pre-shape (per finger, closing_preshape.hpp) and a straight approach line to the grasp
// pose along which the pre-shaped hand stays clear of the object. Candidates, in order: from
// the wrist away from the object's centre, then ±x, ±y, ±z of the object's frame, then world
// up; the first whose whole line (sampled every `sample_spacing`) keeps every fingertip sphere
// and link capsule `clearance` off the surface, and off the table when one is known, wins.
// The arm gets there from above: it turns and travels at a safe height (the object's top plus the
// pre-shaped hand's reach), then comes straight down to the pre-grasp pose (that line checked too).
//
// Frames and units: poses in the world {W}; the object's shape in its frame {O}; m, rad.
// Supervisor thread (allocates; never throws for an approach it cannot find: found is false).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "planner/object_shape.hpp"
#include "planner_online/hand_model.hpp"
#include "sequencer/closing_preshape.hpp"

namespace graspd::sequencer {

struct ApproachSettings {
  double distance = 0.08;        // m from the grasp pose to the pre-grasp pose
  PreshapeSettings preshape;     // each finger's pre-shape (closing_preshape.hpp)
  double clearance = 0.004;      // m between the pre-shaped hand and the surface
  double sample_spacing = 0.005; // m between checks along the line
  double fingertip_radius = 0.0;  // m around the chain's tip point: 0, the tip is the front of the pad
                                  // (the pad itself lies behind it, inside the last link's capsule)
  // z in {W} of the table the object rests on (the request's workspace.table_height): the
  // pre-shaped hand keeps `clearance` above it along the whole way too. None: no table known.
  std::optional<double> table_height;
};

struct Approach {
  bool found = false;
  Eigen::VectorXd preshape;                 // joint angles, rad
  std::vector<FingerPreshape> fingers;      // how each finger was pre-shaped
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // {W}: from the grasp toward the pre-grasp
  Eigen::Isometry3d pregrasp = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d above = Eigen::Isometry3d::Identity();  // the pre-grasp pose raised to safe_height
  double safe_height = 0.0;                 // z in {W}, m: no part of the hand can reach the object above it
  std::string description;                  // which candidate ("radial", "object −y", …) or why none
};

// planned: the plan's joint angles; open: the configured open posture (openings never pass it).
Approach planApproach(const online::HandModel& hand, const planner::ObjectShape& shape,
                      const Eigen::Isometry3d& object_in_world, const Eigen::Isometry3d& grasp,
                      const Eigen::VectorXd& planned, const Eigen::VectorXd& open, const ApproachSettings& settings);

}  // namespace graspd::sequencer
