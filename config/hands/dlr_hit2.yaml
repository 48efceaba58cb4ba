# DLR/HIT II, right hand: five identical 3-DoF fingers (abduction, flexion 1, flexion 2; the
# distal joint follows flexion 2 through a 1:1 steel-wire coupling, seed §6.3 / appendix A).
#
# Units: m, rad, except keys ending in _deg (degrees); kg, N·m/rad, N·m.
# Frames: the hand frame {H} is the wrist flange; fingers flex towards +x of {H}, the finger
# axes point along +z of {H} when straight, the thumb sits at +x +y.
#
# Where the numbers come from:
#   seed appendix A   — the DH table, read as modified (Craig) DH, RotX(alpha) TransX(a)
#                       RotZ(theta) TransZ(d): it gives the straight finger 55 + 25 + 25 mm along
#                       its base x axis, and puts the fingertips of Fig. 7.6 on the 2.25 cm
#                       cylinder within 0.65 mm rms (tests/test_seed_scenario.cpp);
#                       the joint limits; the five base transforms (HandbaseTF, right hand).
#   seed §5.2         — the abduction ordering of the four fingers opposed to the thumb
#                       (eq. 5.4): with these bases a positive abduction moves a fingertip
#                       towards −y of {H}, so index ≤ middle ≤ ring ≤ little keeps them apart.
#   ASSUMED (not in the seed; replace with your hand's identified values):
#     link masses and centres (a nominal 40/20/15 g finger), joint stiffness and torque limits
#     (order of magnitude for a 10 N fingertip at 0.1 m), the fingertip contact centroid at the
#     end of the distal link, and the link capsules and palm plates with their radii (half the
#     ~16 mm proximal link thickness, less towards the tip so the fingertip can touch).
description: DLR/HIT II right hand (seed appendix A; masses, stiffness, torque limits and solids assumed)
units: m, rad except *_deg, kg, N*m/rad, N*m

dh_rows:
  - {alpha: 0.0, a: 0.0, theta: 0.0, d: 0.0, joint: 0}                  # abduction
  - {alpha: 1.5707963267948966, a: 0.0, theta: 0.0, d: 0.0, joint: 1}   # flexion 1
  - {alpha: 0.0, a: 0.055, theta: 0.0, d: 0.0, joint: 2}                # flexion 2 (proximal link 55 mm)
  - {alpha: 0.0, a: 0.025, theta: -1.5707963267948966, d: 0.0, joint: 2, ratio: 1.0}  # distal, coupled 1:1
  - {alpha: -1.5707963267948966, a: 0.0, theta: 3.141592653589793, d: 0.025}          # fingertip frame

joints:
  - {name: abduction, lower_deg: -15, upper_deg: 15, stiffness: 2.0, torque_limit: 1.0}
  - {name: flexion_1, lower_deg: 5, upper_deg: 85, stiffness: 2.0, torque_limit: 1.0}
  - {name: flexion_2, lower_deg: 5, upper_deg: 65, stiffness: 1.5, torque_limit: 0.5}

# What the sensors and motors can do, for graspd's checks of every sample (docs/faults.md).
# ASSUMED: the torque sensors' range (the CAN scaling carries ±3.2767 N·m), and the tracking
# bounds: a motor follows a 60°/s command within a fraction of a degree, a free link deflects its
# spring by about a degree under its own weight.
sensors:
  torque_range: 3.0          # N·m
  tracking: {motor_error_deg: 5, link_error_deg: 20, time_s: 0.3}

link_masses:   # ASSUMED
  - {row: 1, mass: 0.040, center: [0.0275, 0.0, 0.0]}
  - {row: 2, mass: 0.020, center: [0.0125, 0.0, 0.0]}
  - {row: 3, mass: 0.015, center: [0.0, 0.0125, 0.0]}

tip: [0.0, 0.0, 0.0]   # contact centroid in the fingertip frame (ASSUMED: end of the distal link; the
                       # synthetic pad below centres its tactile region here)
# The fingertip surface as a point cloud with its tactile corner sensels (synthetic, made by
# scripts/make_fingertip_cloud.py: the real scan is not public), for the tactile mapping.
fingertip_cloud: dlr_hit2_fingertip.json

# The hand's solids for no penetration (eq. 5.5), ASSUMED dimensions: each link a capsule (a
# segment in the frame after DH row `row`, swollen by `radius`, half the ~16/12/6 mm link
# thickness), the palm two plates (convex polygons in {H} swollen by `half_thickness`). The
# distal capsule stops 12.5 mm short of the tip: the fingertip pad is what touches.
link_capsules:
  - {row: 1, from: [0.005, 0.0, 0.0], to: [0.055, 0.0, 0.0], radius: 0.008}   # proximal link, 55 mm
  - {row: 2, from: [0.0, 0.0, 0.0], to: [0.025, 0.0, 0.0], radius: 0.006}     # medial link, 25 mm
  - {row: 4, from: [0.0, 0.0, -0.025], to: [0.0, 0.0, -0.0125], radius: 0.003} # distal link up to the pad
palm_plates:
  # The palm, in the plane x = 0 of {H} from the wrist to the four finger bases.
  - corners: [[0.0, -0.05, 0.02], [0.0, 0.045, 0.02], [0.0, 0.045, 0.10], [0.0, 0.01, 0.112],
              [0.0, -0.02, 0.108], [0.0, -0.05, 0.09]]
    half_thickness: 0.005
  # The ball of the thumb, from the palm's thumb side out to the thumb's base.
  - corners: [[0.0, 0.04, 0.05], [0.055, 0.045, 0.075], [0.055, 0.045, 0.085], [0.0, 0.04, 0.10]]
    half_thickness: 0.005

abduction:
  joint: 0
  order: [index, middle, ring, little]

fingers:
  - name: thumb
    base: [[0.429051, -0.571047, -0.699872, 0.062569057],
           [0.187173, 0.814200, -0.549586, 0.044544548],
           [0.883675, 0.104803, 0.456218, 0.080044647]]
  - name: index
    base: [[0, -0.087156, 0.996195, -0.002529881],
           [0, -0.996195, -0.087156, 0.036800135],
           [1, 0, 0, 0.108743545]]
  - name: middle
    base: [[0, 0, 1, -0.0037],
           [0, -1, 0, 0.01],
           [1, 0, 0, 0.119043545]]
  - name: ring
    base: [[0, 0.087156, 0.996195, -0.002529881],
           [0, -0.996195, 0.087156, -0.016800135],
           [1, 0, 0, 0.114043545]]
  - name: little
    base: [[0, 0.173648, 0.984808, 0.000971571],
           [0, -0.984808, 0.173648, -0.043396306],
           [1, 0, 0, 0.095043545]]
