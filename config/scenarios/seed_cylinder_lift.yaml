# The seed's cylinder lifted off its table by a plan both worlds' fingertips can make
# (docs/online-control.md, "A plan the fingertips can make"): the lying cylinder of
# seed_cylinder_task.yaml with the table it rests on and only the weight to hold (one task
# state, the centre of mass within 1 cm), and four things the seed's planner does not ask:
#   - every tactile pad within 70° of its contact normal (fingertips.pad_tilt_max_deg);
#   - each fingertip a 3 mm contact sphere behind the pad, as both worlds model it
#     (fingertips.contact_radius): the contacts are where those spheres touch the cylinder, the
#     pads' tilt is measured there, and the spheres keep 2 mm above the table;
#   - every link and the palm 2 mm off the cylinder (links.clearance): a link that touches at
#     the plan meets the object before the pad does;
#   - the weight held at the planned contacts within 90 % of every joint's torque limit, with
#     1 mm of contact uncertainty: graspd's own FORCE problem (task.torque_margin).
# With the seed's 4 mm deviation no posture keeps even force closure with the pads facing.
# Plan it with:
#   graspctl plan config/scenarios/seed_cylinder_lift.yaml
# Keys: docs/graspctl-plan.md.
description: seed cylinder lifted off its table, pads facing, links clear, held within the torque limits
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
  deviation_radius: 0.002      # half the seed's 4 mm
  deviated_points: 4
task:
  mass: 0.1                    # kg (seed §7.3)
  gravity: [0, -9.81, 0]       # gravity in {O} as it lies (the axis is horizontal)
  rotation_axis: [0, 0, 1]
  rotation_deg: [0]            # one state: lifted and held, not turned
  center_of_mass_uncertainty: 0.01
  grasp_force: 20              # N, F_G (as seed_cylinder_task.yaml)
  q_padding: 0.1
  torque_margin: 0.9           # graspd's limits.torque_margin (config/sim/graspd.yaml)
  contact_uncertainty: 0.001   # m, graspd's uncertainty.contact_uncertainty
weights: {compatibility: 1.0}
optimizer:
  seed: 3                      # 1, 4–7, 9, 10: none robust or none held; 2, 8: a contact on an end cap's rim
workspace: {center: [0, 0, 0.3], radius: 0.9, table_height: 0.2275, table_clearance: 0.002}
fingertips: {pad_tilt_max_deg: 70, contact_radius: 0.003}
links: {clearance: 0.002}
