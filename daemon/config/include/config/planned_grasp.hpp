// PlannedGrasp: the offline planner's answer to a PlanRequest, placed in the world — the posture
// (joint angles and wrist pose) with its contacts, normals and deviated contact points. graspctl
// plan prints it; graspd's worker computes it for a goal and the sequencer executes it.
//
// Frames and units: the world frame {W} (the arm's base) for the wrist pose, contacts, normals
// (into the object) and deviated points; m, rad.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "config/plan_request.hpp"
#include "planner/posture_optimizer.hpp"

namespace graspd::config {

struct PlannedGrasp {
  planner::PlanResult result;
  Eigen::Isometry3d wrist_in_world = Eigen::Isometry3d::Identity();
  planner::Matrix3X contacts;               // {W}, m
  planner::Matrix3X normals;                // {W}, unit, into the object
  std::vector<planner::Matrix3X> deviated;  // per finger, {W}
  // Per finger, rad: the angle between the tactile pad's outward normal and `normals` (0: the
  // pad faces its contact; > 90°: the finger touches with the back of its tip). Empty for a
  // plan read from a file; NaN for a finger whose hand names no pad (posture_problem.hpp, PadTilt).
  std::vector<double> pad_tilt;
  // m: the fingertip contact sphere the contacts lie on (the request's fingertips.contact_radius,
  // planner/fingertip_contact.hpp); 0: each contact is its finger's tip point.
  double contact_radius = 0.0;
  double seconds = 0.0;                     // wall time of the planner
};

// Runs the two-stage planner on the request and places the final posture in the world. Never
// throws for an infeasible plan (result.feasible says it, result.failure says why). `cancel`
// stops it early (result.cancelled; planner/cancel_token.hpp).
PlannedGrasp planRequest(const PlanRequest& request, const planner::CancelToken& cancel = {});

}  // namespace graspd::config
