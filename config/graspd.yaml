# graspd's configuration for the real hardware, as the systemd unit installs it
# (/etc/graspd/graspd.yaml): the DLR/HIT II on the CAN bus can0, the PA10 control unit and the
# Tekscan Windows bridge over TCP. The two addresses below are documentation placeholders
# (192.0.2.0/24, RFC 5737, routes nowhere): set your lab's before starting graspd. The simulated
# world's configuration is config/sim/graspd.yaml. Every key is documented in
# docs/configuration.md; units SI, keys ending in _deg are degrees, _ms milliseconds, _hz hertz,
# _s seconds. The stale times and the overrun budget are those docs/faults.md states (a test
# compares them).
description: DLR/HIT II on the PA10 with Tekscan fingertips (lab hardware)
world: hardware
hand: hands/dlr_hit2.yaml
drivers:
  hand:
    plugin: dlr_hit2
    # The hand sends a status cycle every millisecond: 10 missed ones are a dead bus.
    # io_priority: the I/O thread's SCHED_FIFO priority, below loop.priority; require: no start
    # without it (docs/faults.md, "Streams that keep up").
    parameters: {endpoint: "can0", stale_after_ms: 10, fingers: 5, io_priority: 70, io_realtime: require}
  arm:
    plugin: pa10
    # PLACEHOLDER address of the PA10 control unit (host:port).
    parameters: {endpoint: "192.0.2.10:47010", stale_after_ms: 100, io_priority: 70, io_realtime: require}
  tactile:
    plugin: tekscan
    # PLACEHOLDER address of the Tekscan Windows bridge (host:port); regions: the top-left sensel
    # of each fingertip's 4x4 active region on your sheet, in the hand file's finger order.
    parameters: {endpoint: "192.0.2.11:47011", stale_after_ms: 50, regions: "2,0;2,4;2,8;2,12;2,16", io_priority: 70, io_realtime: require}
loop:
  rate_hz: 1000
  priority: 80              # SCHED_FIFO; needs LimitRTPRIO / CAP_SYS_NICE (systemd/graspd.service)
  cpu: -1                   # pin to a CPU (e.g. an isolated one); -1: any
  realtime: require         # refuse to run the loop without its real-time privileges
  lock_memory: true
  # Sustained overruns as a leaky bucket: 100 missed deadlines absorbed, 2 % drained per cycle.
  overrun_budget: 100
  overrun_drain: 0.02
  flight_recorder_cycles: 4000
worker: {nice: 5, planner_threads: 2, poll_ms: 0.5}   # planner threads: cores beside the loop's (set to your PC's)
limits:
  motor_speed_deg_s: 60
  closing_speed_deg_s: 25
  opening_speed_deg_s: 20
  torque_margin: 0.9
  fingertip_force: 10       # N, the DLR/HIT II's fingertip (design.md)
  approach_speed: 0.05      # m/s near the object
  transfer_speed: 0.15      # m/s in free space
  approach_angular_speed_deg_s: 30
  workspace: {center: [0, 0, 0.3], radius: 0.9}
  # pad_tilt_max_deg: 90    # every pad within this of its contact normal (docs/configuration.md); none: any tilt
  # fingertip_contact_radius: 0.003   # m, with pad_tilt_max_deg: plan with the fingertips' contact spheres; 0: tip points
  # plan_held_forces: true  # plan goals so FORCE holds their task within torque_margin (docs/configuration.md); off: the seed's plan
  object_mass: 1.0          # kg, the heaviest object a goal may name
  object_radius: 0.15       # m, the largest bounding radius of an object a goal may name
  friction: {min: 0.05, max: 1.5}   # the friction coefficients a goal may claim
contact:
  on_load: 40               # raw Tekscan units over a 4x4 region: calibrate on your sheet
  off_load: 15
  debounce_frames: 3
  noise_floor: 8
  pitch: 0.0038
  torque_residual_threshold: 0
  stop_kept_deflection: 0
  resolve_distance: 0.001
  slip_distance: 0.008
  lost_cycles: 50
  lost_torque_fraction: 0.3
uncertainty:
  contact_uncertainty: 0.001
  center_of_mass_uncertainty: 0.01
  joint_error_deg: 1.5
timeouts_s: {planning: 30, reaching: 20, closing: 8, contact: 1, force: 2, holding: 10, task_state: 15, release: 20, shutdown: 20}
sequence:
  open_posture_deg: [0, 5, 5]
  approach_distance: 0.08
  preshape_opening_deg: 30
  preshape_standoff: 0.02
  approach_clearance: 0.002
  lift_height: 0.03
  settle_time: 0.3
  force_ramp_time: 0.5
  hold_time: 0.5
  overshoot_deg: 12
  grasp_attempts: 3            # closings per goal: a miss or a contact off its region re-plans where the contacts put the object
record_directory: /var/lib/graspd
state_directory: /var/lib/graspd    # grasp-state.json: whether an object may be in the hand, across restarts
flight_records_kept: 20
objects:
  seed_cylinder: {shape: cylinder, dimensions: {radius: 0.0225, height: 0.13}, mass: 0.1, friction: 0.3}
dds: {domain: 0, interfaces: [], status_rate_hz: 100, object_pose_max_age: 1.0}
plausibility:
  joint_tolerance_deg: 3     # link and motor angles this far past the hand file's limits: bad_sample
  # The PA10-7C's joint ranges (S1 S2 S3 E1 E2 W1 W2), degrees: check your unit's manual.
  arm_joint_limits_deg: [[-177, 177], [-94, 94], [-174, 174], [-137, 137], [-255, 255], [-165, 165], [-255, 255]]
  workspace_margin: 0.2      # m beyond limits.workspace a reported wrist position may lie
  quaternion_tolerance: 0.001
  tactile: {rows: 0, cols: 0, max_count: 255}   # rows, cols: your sheet's size (0: not checked)
