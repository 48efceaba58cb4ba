# mock_world's default scene: the seed's cylinder of liquid (seed §7.3: 100 g, r 2.25 cm,
# h 13 cm, μ 0.3) lying on a table with its axis horizontal, where config/scenarios put it, and
# the DLR/HIT II on the PA10 starting clear of it. Keys: mocks/world/include/mocks/world_config.hpp.
# Units SI; poses in the world frame {W}, z up; orientation [w, x, y, z].
description: seed cylinder on a table, DLR/HIT II on the PA10, Tekscan sheet with five 4x4 regions
hand: ../hands/dlr_hit2.yaml
object:
  shape: cylinder
  dimensions: {radius: 0.0225, height: 0.13}
  pose:
    position: [0.55, 0.0, 0.25]
    orientation: [0.7071067811865476, 0.7071067811865476, 0, 0]
  mass: 0.1
  friction: 0.3
  rolling_resistance: 0.01     # on the table, ASSUMED (mocks/world/include/mocks/rigid_object.hpp)
table_height: 0.2275          # the cylinder rests on it: 0.25 − its radius
wrist:
  position: [0.30, 0.0, 0.45]
  orientation: [1, 0, 0, 0]
endpoints:
  hand: unix:/tmp/graspd-mock-hand.sock   # or a (v)can interface name, e.g. vcan0
  arm: 127.0.0.1:47010                    # the ports config/sim/graspd.yaml connects to (0: the
  tactile: 127.0.0.1:47011                #   kernel picks one; mock_world prints what it got)
  control: 127.0.0.1:47012
rates_hz: {physics: 10000, hand_status: 1000, tactile: 200, arm_state: 200}
physics:
  engine: penalty             # or mujoco (mock_world --engine overrides it; docs/online-control.md, "Two worlds")
  normal_stiffness: 3000      # N/m  (the penalty contacts, rigid_object.hpp)
  normal_damping: 1.0         # N·s/m (c·J²/D ≪ 1: see rigid_object.hpp)
  tangential_stiffness: 2000  # N/m
  tangential_damping: 1.0     # N·s/m
  link_damping: 0.02          # N·m·s/rad
  motor_speed: 2.0            # rad/s
  contact_radius: 0.003       # m
  mujoco:                     # MuJoCo's own (world_config.hpp, MujocoSettings, says why each)
    rate_hz: 2000             # its step, a multiple of the world's 1 kHz tick
    contact_time_constant: 0.004   # s, solref[0]
    contact_damping_ratio: 1.0
    link_armature: 1.0e-5     # kg·m²
    impratio: 10
    noslip_iterations: 10
tactile:
  rows: 8
  cols: 20
  regions: "2,0;2,4;2,8;2,12;2,16"   # top-left sensel of each finger's 4x4 region, finger order of the hand file
  counts_per_newton: 300       # a light touch (0.5 N) registers; a sensel saturates at ~2 N of its share
  spread: 0.003
  noise: 1.0
  seed: 1
faults: []
priority: 60   # SCHED_FIFO for the world's thread where permitted (below graspd's I/O 70 and loop 80)
