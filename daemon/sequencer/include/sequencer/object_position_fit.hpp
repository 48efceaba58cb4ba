// ObjectPositionFit: where the object really is, from the measured contacts. The fingers close
// on an object that may have been nudged from its given pose; the force LP needs the inward
// normals at the real contacts, and a cylinder 7 mm off turns them by up to ~18°, more than a
// friction cone of μ = 0.3 is wide. With the orientation R kept, the translation t of {O} in {H}
// minimises Σ_i sd_O(Rᵀ(p_i − t))² over the measured contact points p_i (sd: the shape's signed
// distance, ∂sd/∂t = −(R n_O)ᵀ), by damped Gauss–Newton (Levenberg) from the given pose; the
// damping keeps what the contacts do not fix (a cylinder's slide along its axis) where it was.
//
// Frames and units: {H} the hand frame, {O} the object's; m.
// Supervisor thread (allocates; never throws: `converged` says whether the fit is usable).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "planner/object_shape.hpp"

namespace graspd::sequencer {

struct PositionFitSettings {
  // Two or three contacts (the closing a finger missed) leave a near-flat valley along which
  // Levenberg creeps: a fit from two contacts 11 mm off stopped unconverged after 30.
  int iterations = 100;
  double damping = 1e-3;         // Levenberg λ, relative to the largest eigenvalue of JᵀJ
  double step_tolerance = 1e-7;  // m: converged when a step is shorter
  double max_shift = 0.02;       // m: a larger correction is not believed (a contact is wrong)…
  double max_rms = 0.003;        // m: …nor one that leaves the contacts this far off the surface
};

struct PositionFit {
  bool converged = false;        // converged and believed (within max_shift and max_rms)
  Eigen::Isometry3d object_in_hand = Eigen::Isometry3d::Identity();  // the corrected pose
  double shift = 0.0;            // m the fit moved the object
  double rms_before = 0.0;       // m, RMS distance of the contacts to the surface, given pose
  double rms_after = 0.0;        // m, and at the pose returned (the given one if not believed)
  double worst_after = 0.0;      // m, the largest distance of a contact to the surface there
  double fitted_rms = 0.0;       // m, RMS at the fitted pose, believed or not
};

PositionFit fitObjectPosition(const planner::ObjectShape& shape, const Eigen::Isometry3d& object_in_hand,
                              const std::vector<Eigen::Vector3d>& contacts_in_hand,
                              const PositionFitSettings& settings = {});

}  // namespace graspd::sequencer
