// LoopRig: graspd's ControlLoop wired to fake drivers and its own buffers, stepped by hand
// (1 kHz of fake time per cycle), as the loop thread would step it.
#pragma once

#include "config/hand_config.hpp"
#include "control/control_loop.hpp"
#include "mocks/fake_drivers.hpp"
#include "support/config_paths.hpp"

namespace graspd::testing {

inline constexpr double kAbduction = 0.1;  // rad (limits ±15°)
inline constexpr double kFlexion = 0.5;    // rad (limits 5°–85° and 5°–65°)

struct LoopRig {
  config::HandConfig hand = config::loadHandConfig(configPath("hands/dlr_hit2.yaml"));
  int joints = hand.model.jointCount();
  mocks::FakeHand fake_hand{joints};
  mocks::FakeTactile fake_tactile{hand.model.fingerCount()};
  mocks::FakeArm fake_arm;
  rt::ToRtBuffer<control::LoopCommand> commands;
  rt::ToRtBuffer<control::ForceSetpoint> forces;
  rt::FromRtBuffer<control::LoopSnapshot> to_supervisor, to_worker;
  control::FlightRecorder recorder{256};
  std::vector<double> stiffness, torque_limits;
  std::unique_ptr<control::ControlLoop> loop;
  std::int64_t now = 1'000'000'000;
  std::uint64_t generation = 0;

  explicit LoopRig(control::ControlLoopSettings settings = defaults()) {
    for (int f = 0; f < hand.model.fingerCount(); ++f)
      for (const auto& j : hand.joints) {
        stiffness.push_back(j.stiffness);
        torque_limits.push_back(j.torque_limit);
      }
    // Links and motors inside every limit: abductions at kAbduction, flexions at kFlexion.
    for (int j = 0; j < joints; ++j)
      fake_hand.sample.joint_position[j] = fake_hand.sample.motor_position[j] = j % 3 == 0 ? kAbduction : kFlexion;
    loop = std::make_unique<control::ControlLoop>(
        hand.model, stiffness, torque_limits, *hand.fingertip_cloud, settings,
        control::LoopDrivers{&fake_hand, &fake_tactile, &fake_arm},
        control::LoopChannels{&commands, &forces, &to_supervisor, &to_worker, nullptr, &recorder, nullptr});
  }
  static control::ControlLoopSettings defaults() {
    control::ControlLoopSettings s;
    s.limits.motor_speed = 1.0;
    s.limits.torque_margin = 0.9;
    s.force_ramp_time = 0.0;  // forces at once; the ramp has its own test
    s.stop_kept_deflection = 1.0;  // the command frozen; the slack stop has its own test
    // The fake hand's motors and links stay where a test puts them: tracking has its own tests.
    s.motor_tracking_error = s.link_tracking_error = 100.0;
    return s;
  }
  void cycle(std::uint64_t missed = 0) {
    loop->cycle(now, missed, 5000);
    now += 1'000'000;
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) cycle();
  }
  // Every flexion to `target`, every abduction to `abduction` (rad).
  control::LoopCommand send(control::HandMode mode, double target = kFlexion, double speed = 1.0,
                            double abduction = kAbduction) {
    control::LoopCommand c;
    c.generation = ++generation;
    c.mode = mode;
    for (int j = 0; j < control::kMaxJoints; ++j) c.target[static_cast<std::size_t>(j)] = j % 3 == 0 ? abduction : target;
    c.speed = speed;
    commands.writeFromNonRt(c);
    return c;
  }
  void send(const control::LoopCommand& c) { commands.writeFromNonRt(c); }
  // Every finger touching (tactile frames past the debounce), and a first force setpoint of
  // `fz` N along each fingertip's z, grasp task 1.
  // Forces solved at the fake hand's present posture, as the worker solves them on a snapshot.
  void solvedHere(control::ForceSetpoint& set) const {
    std::copy(fake_hand.sample.joint_position.begin(), fake_hand.sample.joint_position.begin() + 15, set.link_reference.begin());
  }
  control::ForceSetpoint touchAllWithSetpoint(double fz) {
    cycle();
    for (int f = 0; f < 5; ++f) fake_tactile.press(f, 60);
    cycles(5);
    control::ForceSetpoint set;
    set.generation = 1;
    set.task_id = 1;
    set.finger_count = 5;
    set.force.fill({0.0, 0.0, fz});
    solvedHere(set);
    return set;
  }
  const control::LoopSnapshot& snap() const { return loop->snapshot(); }
  double command(int j) const { return snap().motor_command[static_cast<std::size_t>(j)]; }
};

}  // namespace graspd::testing
