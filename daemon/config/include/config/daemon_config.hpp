// DaemonConfig: graspd's configuration file (config/graspd.yaml; every key is documented in
// docs/configuration.md) — the hand model, the drivers by plugin name with their parameters,
// the control loop's rate, priority, CPU and real-time policy, the worker, the command limits,
// contact detection, the uncertainty defaults, the sequencer's time-outs, the fault thresholds,
// the record directory, a library of known objects, and the DDS settings the adapter uses.
//
// Units: SI inside (m, rad, N, N·m, s); keys ending in _deg are degrees, _ms milliseconds, _hz
// hertz, converted here. Every error is a ConfigError "FILE:LINE: key.path: expectation";
// unknown keys are errors. Nothing is half-loaded: loadDaemonConfig returns a whole config or
// throws.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "config/dds_security_files.hpp"
#include "config/hand_config.hpp"
#include "config/json_fields.hpp"

namespace graspd::config {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, const std::string& expectation);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 0 when the key is missing (the line of its parent)
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

struct DriverChoice {
  std::string plugin;                                  // name ("pa10") or path of the .so
  std::vector<std::pair<std::string, std::string>> parameters;  // as written, key → text
};

enum class RealtimeRequirement { Require, Warn };

struct LoopConfig {
  double rate_hz = 1000.0;  // the control loop's period is 1 / rate_hz
  int priority = 80;        // SCHED_FIFO 1 … 98 (99 stays for the kernel's watchdogs)
  int cpu = -1;             // pinned CPU, −1: any
  RealtimeRequirement realtime = RealtimeRequirement::Warn;
  bool lock_memory = true;
  // Sustained overruns (control_loop.hpp): missed deadlines the loop absorbs, drained per cycle.
  double overrun_budget = 100.0;
  double overrun_drain = 0.02;
  int flight_recorder_cycles = 4000;  // the last N cycles kept for a fault dump (4 s at 1 kHz)
};

struct WorkerConfig {
  int nice = 5;             // SCHED_OTHER niceness of the worker (lower priority than the loop)
  int planner_threads = 1;  // threads of the offline planner's job pool
  double poll_ms = 0.5;     // how often the worker looks for jobs (and at contacts when not holding)
};

struct LimitsConfig {
  double motor_speed = 1.0;        // rad/s: fastest change of any motor command
  double closing_speed = 0.4;      // rad/s: fingers toward the planned angles
  double opening_speed = 0.3;      // rad/s: the slow opening of a safe state
  double torque_margin = 1.0;      // commanded K(θ − q) ≤ torque_margin · torque limit
  double fingertip_force = 10.0;   // N: no desired fingertip force above this (DLR/HIT II)
  double approach_speed = 0.05;    // m/s: the arm's linear speed near the object
  double transfer_speed = 0.2;     // m/s: the arm's linear speed in free space (to the pre-grasp)
  double approach_angular_speed = 0.5;  // rad/s
  Eigen::Vector3d workspace_center{0.0, 0.0, 0.3};  // {W}, m
  double workspace_radius = 0.9;   // m: no wrist command outside this sphere
  // z in {W} of the table objects rest on, m: a goal whose request names none is planned with
  // the hand kept table_clearance above it (config/table_plane.hpp). None: no table is known.
  std::optional<double> table_height;
  double table_clearance = 0.003;  // m
  // rad: a goal whose request names no fingertips.pad_tilt_max_deg is planned with every tactile
  // pad within this of its contact normal (planner/posture_problem.hpp, PadTilt). None: any tilt,
  // as the seed's point fingertips (docs/graspctl-plan.md says what that costs).
  std::optional<double> pad_tilt_max;
  // m: with pad_tilt_max, such a goal is planned with this fingertip contact sphere instead of
  // the seed's tip points (planner/fingertip_contact.hpp; both worlds' fingertips are 3 mm
  // spheres). 0: the tip points.
  double fingertip_contact_radius = 0.0;
  // A goal with a task whose request names no task.torque_margin is planned so that its task is
  // held at the planned contacts within torque_margin of the torque limits, with the force LP's
  // contact uncertainty (planner/held_forces.hpp): the check FORCE makes, before the approach.
  // Off by default: at the seed task's planned contacts the turn to 60° is not held with the
  // demo's 2 cm box, where the contacts the penalty world's fingers find are.
  bool plan_held_forces = false;
  double object_mass = 1.0;        // kg: the heaviest object a goal may name (the hand's payload)
  double object_radius = 0.15;     // m: the largest bounding radius of an object a goal may name
                                   //   (the DLR/HIT II spans about 0.2 m)
  double friction_min = 0.05;      // the friction coefficients a goal may claim: below, no grasp
  double friction_max = 1.5;       //   holds by friction; above, the claim is not a real material
};

struct ContactConfig {
  double on_load = 60.0;   // raw Tekscan units over the 4 × 4 region
  double off_load = 25.0;
  int debounce_frames = 3;
  int noise_floor = 8;     // raw units subtracted from every sensel
  double pitch = 0.0038;   // m between sensel centres
  double torque_residual_threshold = 0.0;  // N·m, 0: tactile alone stops fingers
  // Share of a joint spring's deflection a finger keeps when it stops on contact: 0 lets the
  // spring go slack, so the finger rests where it touched and does not push a light object away
  // before the others arrive; 1 freezes the motor command (the thesis's literal stop).
  double stop_kept_deflection = 0.0;
  double resolve_distance = 0.001;  // m: contacts moved this far → the worker re-solves
  double slip_distance = 0.008;     // m: a contact moved this far on the fingertip → slip
  int lost_cycles = 50;             // cycles without tactile contact and torque → contact lost
  double lost_torque_fraction = 0.3;  // of the expected contact torque
};

struct UncertaintyConfig {
  double contact_uncertainty = 0.004;        // δp_max of the force LP, m
  double center_of_mass_uncertainty = 0.01;  // m, half-width, when a goal gives none
  double joint_error = 1.5 * 3.14159265358979323846 / 180.0;  // rad
};

struct TimeoutConfig {
  double planning = 30.0;  // s, for every waiting state
  double reaching = 20.0;
  double closing = 8.0;
  double contact = 1.0;
  double force = 2.0;
  double holding = 10.0;   // lifting and settling
  double task_state = 15.0;
  double release = 15.0;
  // SIGTERM with an object in the hand: how long graspd may take to put it down (ABORT's path)
  // before it holds where it is and exits. Below the unit's TimeoutStopSec (30 s), with room
  // for the rest of the shutdown; the simulated put-down takes 3–6 s.
  double shutdown = 20.0;
};

struct SequenceConfig {
  Eigen::VectorXd open_posture;   // rad, one per joint: the hand before closing and after release
  double approach_distance = 0.08;  // m: the pre-grasp pose, this far back along the approach line
  // The pre-shape, per finger (sequencer/closing_preshape.hpp): the flexions opened from the plan
  // by up to preshape_opening, or the tip backed off its contact by up to preshape_standoff along
  // the surface normal, whichever closes cleanly onto the planned contact with the larger gap.
  double preshape_opening = 0.45;   // rad (≈ 26°)
  double preshape_standoff = 0.02;  // m
  double approach_clearance = 0.004;  // m the pre-shaped hand keeps off the object on the way in
  // m above where it rested that the object is put down: the contacts locate it in the hand again
  // before it goes down (a task may have let it sink a few mm), and the table takes it after this drop.
  double put_down_clearance = 0.002;
  double lift_height = 0.05;      // m: the object is lifted this far before the task
  double settle_time = 0.5;       // s: held still after each arm motion before it is judged
  // s over which the first forces of a grasp grow from 0 to full, all in proportion (balanced at
  // every scale), before the settle time and the lift.
  double force_ramp_time = 0.5;
  double hold_time = 1.0;         // s in HOLDING and in each task state (a goal may set more)
  double overshoot = 0.15;        // rad: fingers close this far past the planned angles
  // How many times a goal closes the hand on its object: a closing that finds the object off its
  // planned pose (a finger that misses, a contact outside its region) locates the object from
  // the contacts it has, re-plans there, re-opens and tries again, up to this many closings in all.
  // 1: no retry. 3 by default: in the simulated world a retry after a nudge succeeds at once, and
  // a third closing that fails too points at a wrong object model, not at a pose error.
  int grasp_attempts = 3;
};

struct ObjectEntry {  // an entry of the object library, in the plan request's terms
  std::string name;
  Json object;       // shape, dimensions (and optionally pose), as a request's `object`
  double mass = 0.0;       // kg
  double friction = 0.0;   // μ
};

// The bounds every driver sample is checked against before use (control/sample_check.hpp); the
// hand's joint limits come from the hand file, its torque range from the hand file's sensors.
struct PlausibilityConfig {
  double joint_tolerance = 3.0 * 3.14159265358979323846 / 180.0;  // rad past a joint limit
  // The arm's joint limits, rad (the PA10-7C's ranges by default; check your unit's manual).
  std::vector<std::pair<double, double>> arm_joint_limits;
  double workspace_margin = 0.2;      // m beyond limits.workspace's radius a wrist may report
  double quaternion_tolerance = 1e-3; // |‖q‖ − 1| of the reported orientation
  int tactile_rows = 0, tactile_cols = 0;  // the sheet's size; 0: not checked
  int tactile_max_count = 255;        // raw counts a sensel can report
};

// Whether the file is for the real hardware (the default; what the unit installs) or for the
// simulated world. --check-config names simulation-only values in a hardware file.
enum class WorldKind { Hardware, Simulation };

struct DdsConfig {
  int domain = 0;
  std::vector<std::string> interfaces;  // empty: shared memory and loopback only
  double status_rate_hz = 100.0;
  // s, 1: the oldest graspd/object_pose sample a goal with POSE_FROM_TOPIC may take (its latency
  // plus its time at graspd). A perception node writes at 10–30 Hz; a second without a word means
  // it stopped, and an object seen a second ago may have been moved since.
  double object_pose_max_age = 1.0;
  // DDS Security (docs/dds.md, "Security"): off when empty. Required once `interfaces` names a
  // network interface, unless allow_insecure_network says in so many words that anyone on that
  // network may command the hand.
  DdsSecurityFiles security;
  bool allow_insecure_network = false;
};

struct DaemonConfig {
  std::string path;                     // the file it came from
  std::string hand_path;                // resolved
  HandConfig hand;
  std::vector<std::string> plugin_directories;  // searched before the built-in directory
  DriverChoice hand_driver, arm_driver, tactile_driver;
  LoopConfig loop;
  WorkerConfig worker;
  LimitsConfig limits;
  ContactConfig contact;
  UncertaintyConfig uncertainty;
  TimeoutConfig timeouts;
  SequenceConfig sequence;
  std::string record_directory;
  // Where graspd keeps its grasp state across restarts (grasp-state.json: whether an object may
  // be in the hand, and where it was taken); systemd's StateDirectory, /var/lib/graspd.
  std::string state_directory;
  int flight_records_kept = 20;
  std::vector<ObjectEntry> objects;
  DdsConfig dds;
  PlausibilityConfig plausibility;
  WorldKind world = WorldKind::Hardware;
};

// What a hardware configuration holds that only suits the simulated world, each naming its key
// ("drivers.hand.parameters.endpoint: a socket under /tmp …"). Empty for a simulation file.
std::vector<std::string> simulationValuesIn(const DaemonConfig& config);

// Reads and validates a configuration file (YAML). Relative paths in it (the hand, the record
// directory, plugin directories) are resolved against the file's folder. Throws ConfigError.
DaemonConfig loadDaemonConfig(const std::string& path);

}  // namespace graspd::config
