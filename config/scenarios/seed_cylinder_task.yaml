# The seed's task (seed §7.3.1, Fig. 7.4): the cylinder of liquid is turned about its z axis
# through four states while held; the weight of its 100 g, seen in the object frame, sweeps the
# x–y plane, and the centre of mass is uncertain by 3 cm each way. The task wrench set is the
# Q of the stage-1 Q-distance (§7.1.1) and the set every deviated contact must keep (§7.1.2).
# Keys: docs/graspctl-plan.md.
description: seed cylinder of liquid rotated about z with 3 cm centre-of-mass uncertainty (seed 7.3.1)
hand: ../hands/dlr_hit2.yaml
object:
  shape: cylinder
  dimensions: {radius: 0.0225, height: 0.13}
  pose:
    position: [0.55, 0.0, 0.25]
    orientation: [0.7071067811865476, 0.7071067811865476, 0, 0]   # axis horizontal (world −y)
friction: 0.3
cone_edges: 8
uncertainty:
  joint_error_deg: 1.5
  deviation_radius: 0.004
  deviated_points: 4
  friction_reduction: 1.5
task:
  mass: 0.1                    # kg (seed §7.3)
  gravity: [0, -9.81, 0]       # gravity in {O} in the first state (the axis is horizontal)
  rotation_axis: [0, 0, 1]     # the object turns about its own axis
  rotation_deg: [0, 30, 60, 90]   # ASSUMED: the four states of Fig. 7.4 (the figure is not in the text)
  center_of_mass_uncertainty: 0.03
  grasp_force: 20              # N, F_G: the sum of normal forces the task may use (ASSUMED)
  q_padding: 0.1
weights: {compatibility: 1.0}
optimizer:
  seed: 1
workspace: {center: [0, 0, 0.3], radius: 0.9}
