# The seed's planning scenario (seed §5.3 and §7.3.2): the DLR/HIT II grasps a cylinder of
# radius 2.25 cm and height 13 cm, μ = 0.3 (the seed's conservative choice), 8-sided friction
# cones, four deviated points 4 mm around every contact (the seed's figure for the hand's 1.5°
# joint error). Plan it with:  graspctl plan config/scenarios/seed_cylinder.yaml
# Keys: docs/graspctl-plan.md.
description: seed cylinder, force closure with robustness to 4 mm contact deviation (seed 5.3)
hand: ../hands/dlr_hit2.yaml
object:
  shape: cylinder
  dimensions: {radius: 0.0225, height: 0.13}
  pose:                        # world frame (the PA10's base); ASSUMED: in front of the arm
    position: [0.55, 0.0, 0.25]
    orientation: [1, 0, 0, 0]  # w, x, y, z: the cylinder's axis along world z
friction: 0.3
cone_edges: 8
uncertainty:
  joint_error_deg: 1.5         # DLR/HIT II joint position error (seed §5.3)
  deviation_radius: 0.004      # the seed's 4 mm (leave out to derive it from the joint error)
  deviated_points: 4
  friction_reduction: 1.5      # robustness study: μ drawn from [μ/1.5, μ]
weights: {compatibility: 1.0, d_prime: 0.0}
optimizer:
  seed: 1                      # deterministic: the same seed gives the same plan (the default)
workspace: {center: [0, 0, 0.3], radius: 0.9}   # ASSUMED PA10 reach about its shoulder
