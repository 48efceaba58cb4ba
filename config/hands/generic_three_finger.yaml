# A generic three-finger hand (not a real product): three identical fingers at 120° on a circle
# of radius 4 cm around the wrist axis z of {H}, each with abduction and two independent
# flexions (no coupling), all flexing towards the axis. It exists to prove that nothing in
# graspd is tied to five fingers or to the DLR/HIT II: tests plan grasps with it.
#
# Units: m, rad, except keys ending in _deg; kg, N·m/rad, N·m. Every value is invented for the
# purpose; the structure mirrors config/hands/dlr_hit2.yaml.
description: generic three-finger hand (invented numbers, for tests and examples)
units: m, rad except *_deg, kg, N*m/rad, N*m

dh_rows:
  - {alpha: 0.0, a: 0.0, theta: 0.0, d: 0.0, joint: 0}
  - {alpha: 1.5707963267948966, a: 0.0, theta: 0.0, d: 0.0, joint: 1}
  - {alpha: 0.0, a: 0.06, theta: 0.0, d: 0.0, joint: 2}
  - {alpha: 0.0, a: 0.045, theta: 0.0, d: 0.0}

joints:
  - {name: abduction, lower_deg: -20, upper_deg: 20, stiffness: 2.0, torque_limit: 1.0}
  - {name: flexion_1, lower_deg: -10, upper_deg: 90, stiffness: 2.0, torque_limit: 1.0}
  - {name: flexion_2, lower_deg: 0, upper_deg: 90, stiffness: 1.5, torque_limit: 0.6}

link_masses:
  - {row: 1, mass: 0.05, center: [0.03, 0.0, 0.0]}
  - {row: 2, mass: 0.03, center: [0.02, 0.0, 0.0]}

tip: [0.0, 0.0, 0.0]

# Solids for no penetration (eq. 5.5): link capsules (the distal one stops 20 mm short of the
# tip, where the pad touches) and the round palm as a hexagonal plate at z = 0 of {H}.
link_capsules:
  - {row: 1, from: [0.01, 0.0, 0.0], to: [0.06, 0.0, 0.0], radius: 0.007}
  - {row: 2, from: [0.0, 0.0, 0.0], to: [0.025, 0.0, 0.0], radius: 0.004}
palm_plates:
  - corners: [[0.045, 0.0, 0.0], [0.0225, 0.038971, 0.0], [-0.0225, 0.038971, 0.0],
              [-0.045, 0.0, 0.0], [-0.0225, -0.038971, 0.0], [0.0225, -0.038971, 0.0]]
    half_thickness: 0.008

fingers:   # base x along z of {H}, flexion (base z) towards the axis
  - name: a
    base: [[0, 0, -1, 0.04], [0, 1, 0, 0.0], [1, 0, 0, 0.0]]
  - name: b
    base: [[0, -0.8660254037844386, 0.5, -0.02], [0, -0.5, -0.8660254037844386, 0.034641016151377546], [1, 0, 0, 0.0]]
  - name: c
    base: [[0, 0.8660254037844386, 0.5, -0.02], [0, -0.5, 0.8660254037844386, -0.034641016151377546], [1, 0, 0, 0.0]]
