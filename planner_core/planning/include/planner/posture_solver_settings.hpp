// PostureSolverSettings: the numerical constants of the posture optimisation (seed §5.2–5.3,
// §7.1; posture_optimizer.hpp) that a request does not set — NLopt's SLSQP tolerances, the
// polish onto the surface, the best-iterate filter and the (1+1) evolution strategy of the
// margin search. Every field says its unit, its nominal value and why it has it; the nominal
// values are what every plan in config/scenarios/ was made with (tests/planner/ compares).
//
// Units: m for surface distances and wrist translation, rad for angles and joint steps;
// "v units" mix both, as the posture vector does (posture_problem.hpp).
#pragma once

namespace graspd::planner {

struct SlsqpSettings {
  // m: NLopt's tolerance on each fingertip's signed distance to the surface (an equality).
  // SLSQP only gets near it; the surface polish then takes the fingertips to 1e-13 m.
  double equality_tolerance = 1e-10;
  // m or rad: tolerance on each inequality row (abduction order, clearance, d_Q, margins).
  double inequality_tolerance = 1e-10;
  // Relative step and objective change at which a run stops (NLopt's xtol_rel, ftol_rel). A
  // step of 1e-7 of v is ~1e-7 rad at the joints, far below the 1.5° joint error the plan must
  // tolerate. The values are those every stored plan was made with, not tuned separately.
  double x_tolerance_rel = 1e-7;
  double f_tolerance_rel = 1e-9;
  // Scale of stage 2's objectives. SLSQP's first step is the steepest-descent step of an
  // identity Hessian, so the objective's scale sets how far it jumps: stage 2's objectives are
  // O(1) at the start and a full step flings the fingertips centimetres off the surface; scaled
  // by 1e-3 the BFGS update learns the curvature within a few iterations instead.
  double stage2_objective_scale = 1e-3;
};

struct IterateAcceptance {
  // m or rad: a polished iterate meets the RHC (surface, ordering, clearance) and force
  // closure within this. SLSQP's iterates meet their linearisations to ~1e-8; 1e-7 is one
  // order of headroom.
  double constraint_slack = 1e-7;
  // Before polishing an iterate to see whether it is the run's best: inequality rows further
  // out than this (m or rad) or fingertips further off the surface (m) are not worth it.
  double candidate_inequality_gap = 1e-5;
  double candidate_surface_gap = 1e-4;
  // rad: a joint this far beyond its limit breaks the RHC (the bounds clamp v, so only
  // round-off can put it there).
  double joint_limit_tolerance = 1e-12;
  // m or rad: the tolerance of the constraint report (which families count as active).
  double report_tolerance = 1e-7;
  // Fraction of a bound within which a constraint counts as active in the plan's report:
  // SLSQP stops within its tolerances of an active bound, 1 % covers them.
  double active_bound_fraction = 0.01;
};

struct SurfacePolish {
  // Minimum-norm Gauss–Newton steps putting the fingertips on the surface to round-off. At the
  // end of a run the correction is ~1e-7 rad, so nothing else moves measurably.
  int max_iterations = 20;   // Gauss–Newton converges quadratically from ~1e-8; a hard stop
  double tolerance = 1e-13;  // m: |signed distance| at which every fingertip is on the surface
  // v units: a correction this large is not a polish (the iterate is elsewhere); leave it to
  // the constraint report.
  double max_step = 1e-2;
};

struct MarginSearchSettings {
  // The (1+1) evolution strategy in the surface constraints' tangent space
  // (src/posture/margin_search.hpp): a step is σ · scale · N(0, 1) per variable; the scales,
  // per unit σ —
  double joint_scale = 1.0;     // rad: the order of a joint's range
  double wrist_scale = 0.02;    // m: a unit step moves the hand ~2 cm …
  double rotation_scale = 0.2;  // rad: … and turns it by about as much at ~10 cm reach
  double initial_sigma = 0.05;  // the first steps are ~1 mm and ~0.6°: local moves
  // A success rule in the spirit of Rechenberg's 1/5: grow after a success, shrink after a
  // failure; 1.5 and 0.85 hold σ steady at a success rate of ln(1/0.85)/ln(1.5/0.85) ≈ 29 %.
  double sigma_growth = 1.5;
  double sigma_shrink = 0.85;
  double max_sigma = 1.0;   // never steps beyond the scales themselves
  double min_sigma = 1e-4;  // keeps the search from freezing after a run of failures
  // Stage 2's first phase raises the smallest margin term to this many times its bound m_D
  // before maximising c (headroom so that c's optimisation does not press on it at once).
  double target_factor = 2.0;
};

struct PostureSolverSettings {
  SlsqpSettings slsqp;
  IterateAcceptance acceptance;
  SurfacePolish polish;
  MarginSearchSettings margin_search;
};

}  // namespace graspd::planner
