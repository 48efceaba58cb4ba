# graspd's configuration for the simulated world: mock_world started with config/sim/mock_world.yaml
# serves the hand (CAN frames on a Unix socket), the arm and the tactile bridge on the endpoints
# below. The demo, the tests and the README's mock_world example use this file; the real hardware's
# is config/graspd.yaml (what the systemd unit installs). Every key is documented in
# docs/configuration.md; units SI, keys ending in _deg are degrees, _ms milliseconds, _hz hertz,
# _s seconds.
description: DLR/HIT II on the PA10 with Tekscan fingertips, in mock_world
world: simulation   # --check-config does not hold the simulation's values below against it
hand: ../hands/dlr_hit2.yaml
drivers:
  hand:
    plugin: dlr_hit2
    # 60 ms, not the real hand's 10: mock_world is an ordinary process sharing a virtual machine
    # (stalls of 10 to 20 ms of both processes were seen on a 2-core VM).
    # io_priority: the driver I/O threads run SCHED_FIFO below the loop where the process may
    # (io_realtime warn: an ordinary thread otherwise, said at start-up).
    parameters: {endpoint: "unix:/tmp/graspd-mock-hand.sock", stale_after_ms: 60, fingers: 5, io_priority: 70}
  arm:
    plugin: pa10
    parameters: {endpoint: "127.0.0.1:47010", stale_after_ms: 100, io_priority: 70}
  tactile:
    plugin: tekscan
    parameters: {endpoint: "127.0.0.1:47011", stale_after_ms: 50, regions: "2,0;2,4;2,8;2,12;2,16", io_priority: 70}
loop:
  rate_hz: 1000
  priority: 80              # SCHED_FIFO; needs LimitRTPRIO / CAP_SYS_NICE (systemd/graspd.service)
  cpu: -1                   # pin to a CPU (e.g. an isolated one); -1: any
  realtime: warn            # warn: run without the privileges and say so; require: refuse
  lock_memory: true
  # Sustained overruns: missed deadlines absorbed before an overrun fault, and drained per cycle.
  # Set for a shared 2-core VM running mock_world beside graspd, whose vCPU stalls (2–10 ms,
  # tens per second under load) no priority prevents; on a dedicated real-time host use the
  # defaults, 100 and 0.02. Measured here: bursts of 2–10 ms stalls, up to ~60 per second.
  overrun_budget: 2000
  overrun_drain: 0.3
  flight_recorder_cycles: 4000
worker: {nice: 5, planner_threads: 1, poll_ms: 0.5}
limits:
  motor_speed_deg_s: 60
  closing_speed_deg_s: 25
  opening_speed_deg_s: 20
  torque_margin: 0.9
  fingertip_force: 10       # N, the DLR/HIT II's fingertip (design.md)
  approach_speed: 0.05      # m/s near the object
  transfer_speed: 0.15      # m/s in free space
  approach_angular_speed_deg_s: 30
  # No table_height here (the world's table is at 0.2275): planned with the table, the seed's
  # task on its lying cylinder has no robust posture (docs/online-control.md, "Two worlds").
  workspace: {center: [0, 0, 0.3], radius: 0.9}
  # pad_tilt_max_deg: 90    # every pad within this of its contact normal (docs/configuration.md); none: any tilt
  # fingertip_contact_radius: 0.003   # m, with pad_tilt_max_deg: plan with the fingertips' contact spheres; 0: tip points
  # plan_held_forces: true  # plan goals so FORCE holds their task within torque_margin (docs/configuration.md); off: the seed's plan
  object_mass: 1.0          # kg, the heaviest object a goal may name
  object_radius: 0.15       # m, the largest bounding radius of an object a goal may name
  friction: {min: 0.05, max: 1.5}   # the friction coefficients a goal may claim
contact:
  on_load: 40               # raw Tekscan units over a 4x4 region (~0.4 N in mock_world)
  off_load: 15
  debounce_frames: 3
  noise_floor: 8
  pitch: 0.0038
  torque_residual_threshold: 0
  stop_kept_deflection: 0   # a stopped finger's spring goes slack: it rests where it touched
  resolve_distance: 0.001
  slip_distance: 0.008
  lost_cycles: 50
  lost_torque_fraction: 0.3
uncertainty:
  contact_uncertainty: 0.001   # m, δp_max of the force LP: the tactile contact's own uncertainty
  center_of_mass_uncertainty: 0.01
  joint_error_deg: 1.5
timeouts_s: {planning: 30, reaching: 20, closing: 8, contact: 1, force: 2, holding: 10, task_state: 15, release: 20, shutdown: 20}
sequence:
  open_posture_deg: [0, 5, 5]   # per finger: abduction, flexion 1, flexion 2 (all fingers alike)
  approach_distance: 0.08      # m: the pre-grasp pose, back along a collision-free approach line
  preshape_opening_deg: 30     # per finger, the flexions open up to this far from the plan for the approach,
  preshape_standoff: 0.02      # m ... or the tip backs off its contact up to this far along the normal
  approach_clearance: 0.002
  lift_height: 0.03
  settle_time: 0.3
  force_ramp_time: 0.5
  hold_time: 0.5
  overshoot_deg: 12
  grasp_attempts: 3            # closings per goal: a miss or a contact off its region re-plans where the contacts put the object
record_directory: ../../build/records   # under systemd: /var/lib/graspd (the unit passes --record-directory)
state_directory: ../../build/state      # whether an object may be in the hand, across restarts (systemd: /var/lib/graspd)
flight_records_kept: 20
objects:
  seed_cylinder: {shape: cylinder, dimensions: {radius: 0.0225, height: 0.13}, mass: 0.1, friction: 0.3}
dds: {domain: 0, interfaces: [], status_rate_hz: 100, object_pose_max_age: 1.0}
plausibility:
  joint_tolerance_deg: 3
  workspace_margin: 0.2
  tactile: {rows: 8, cols: 20, max_count: 255}   # mock_world's sheet (config/sim/mock_world.yaml)
