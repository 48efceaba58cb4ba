// Every driver sample is checked against the device's model before the loop uses it
// (control/sample_check.hpp): a hand reporting angles at the int16 extremes, NaN angles or
// torques, an absurd arm pose, a zero quaternion, tactile counts beyond the sheet's. Each is a
// bad_sample fault latched within one cycle that names the device, field, index and value, and
// no command the hand is sent ever leaves the hand file's limits. Also: repeated write
// failures latch hand_link, a motor or link that does not follow is a tracking fault naming the
// joint, and none of it allocates. Bounds are derived from the hand file's degrees by hand.
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "control/fault_description.hpp"
#include "loop_rig.hpp"
#include "support/allocation_guard.hpp"
#include "support/hand_file_limits.hpp"

namespace {

using graspd::control::FaultField;
using graspd::control::HandMode;
using graspd::control::LoopFault;
using graspd::drivers::DeviceKind;
using graspd::testing::LoopRig;

using graspd::testing::kDeg;

// Every command written must be inside the hand file's limits (checked as it is written).
struct LimitWatch {
  int outside = 0;
  int writes = 0;
  void check(const std::vector<double>& command, int joints) {
    ++writes;
    for (int j = 0; j < joints; ++j)
      if (!graspd::testing::insideHandLimits(j, command[static_cast<std::size_t>(j)])) ++outside;
  }
};

void runWatching(LoopRig& rig, LimitWatch& watch, int cycles) {
  for (int i = 0; i < cycles; ++i) {
    const int before = rig.fake_hand.writes;
    rig.cycle();
    if (rig.fake_hand.writes != before) watch.check(rig.fake_hand.last_command, rig.joints);
  }
}

}  // namespace

TEST_CASE("A hand at the int16 extremes from its first sample is bad_sample at once, and no command is ever sent", "[control][samples]") {
  LoopRig rig;
  for (int f = 0; f < 5; ++f) {
    rig.fake_hand.sample.joint_position[3 * f] = rig.fake_hand.sample.motor_position[3 * f] = 3.2767;
    rig.fake_hand.sample.joint_position[3 * f + 1] = rig.fake_hand.sample.motor_position[3 * f + 1] = -3.2768;
    rig.fake_hand.sample.joint_position[3 * f + 2] = rig.fake_hand.sample.motor_position[3 * f + 2] = 3.2767;
  }
  rig.send(HandMode::MoveTo, 0.5, 1.0);
  rig.cycle();
  const auto& s = rig.snap();
  REQUIRE(s.fault == LoopFault::BadSample);
  CHECK(s.fault_detail.has_device);
  CHECK(s.fault_detail.device == DeviceKind::Hand);
  CHECK(s.fault_detail.field == FaultField::LinkAngle);
  CHECK(s.fault_detail.index == 0);
  CHECK(s.fault_detail.value == 3.2767);
  CHECK(s.fault_detail.bound == Approx(18 * kDeg));  // 15° + 3°
  rig.cycles(2000);
  CHECK(rig.fake_hand.writes == 0);  // the commands were never initialised from an implausible hand
  CHECK_FALSE(rig.snap().hand_ready);
  const std::string text = graspd::control::describeFault(s.fault, s.fault_detail, {"thumb.abduction"});
  CHECK(text == "bad_sample: hand joint_position[0] (thumb.abduction) = 3.277 rad, beyond 0.3142 rad (the limit and its tolerance)");
}

TEST_CASE("A plausible hand that starts reporting NaN, out-of-limit or out-of-range values faults within one cycle, commands inside the limits", "[control][samples]") {
  struct Case {
    const char* what;
    int joint;
    double link, motor, torque;
    FaultField field;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {"link angle NaN", 4, nan, 0.5, 0.0, FaultField::LinkAngle},
      {"motor angle +Inf", 7, 0.5, std::numeric_limits<double>::infinity(), 0.0, FaultField::MotorAngle},
      {"flexion_1 past 85° + 3°", 1, 89 * kDeg, 0.5, 0.0, FaultField::LinkAngle},
      {"torque NaN", 2, 0.5, 0.5, nan, FaultField::JointTorque},
      {"torque beyond the sensor's 3 N·m", 5, 0.5, 0.5, -3.5, FaultField::JointTorque},
  };
  for (const Case& c : cases) {
    DYNAMIC_SECTION(c.what) {
      LoopRig rig;
      LimitWatch watch;
      rig.send(HandMode::MoveTo, 0.8, 1.0);
      runWatching(rig, watch, 50);
      REQUIRE(rig.snap().fault == LoopFault::None);
      REQUIRE(watch.writes == 50);
      auto& sample = rig.fake_hand.sample;
      sample.joint_position[c.joint] = c.link;
      sample.motor_position[c.joint] = c.motor;
      sample.joint_torque[c.joint] = c.torque;
      rig.cycle();  // within one cycle
      const auto& s = rig.snap();
      REQUIRE(s.fault == LoopFault::BadSample);
      CHECK(s.fault_detail.device == DeviceKind::Hand);
      CHECK(s.fault_detail.field == c.field);
      CHECK(s.fault_detail.index == c.joint);
      runWatching(rig, watch, 500);
      CHECK(watch.outside == 0);
    }
  }
  SECTION("just inside the tolerance is accepted") {
    LoopRig rig;
    rig.fake_hand.sample.joint_position[1] = 87.9 * kDeg;  // 85° + 2.9°
    rig.fake_hand.sample.motor_position[2] = 2.1 * kDeg;   // 5° − 2.9°
    rig.fake_hand.sample.joint_position[2] = 6 * kDeg;     // the torque window around it holds 5°
    rig.fake_hand.sample.joint_torque[0] = 2.99;
    rig.cycles(10);
    CHECK(rig.snap().fault == LoopFault::None);
    // The commands start at the motors clamped into the limits: 2.1° becomes 5°.
    CHECK(rig.command(2) == Approx(5 * kDeg));
  }
}

TEST_CASE("Absurd but finite arm states are bad_sample naming the field and value", "[control][samples]") {
  struct Case {
    const char* what;
    graspd::drivers::ArmSample sample;
    FaultField field;
  };
  graspd::drivers::ArmSample far, joints, zero_q, nan_x;
  far.pose.position = {1e300, 0.0, 0.0};
  joints.joints[3] = 1e6;
  zero_q.pose.orientation = {0.0, 0.0, 0.0, 0.0};
  nan_x.pose.position[2] = std::numeric_limits<double>::quiet_NaN();
  for (const Case& c : {Case{"pose at 1e300 m", far, FaultField::ArmPosition}, Case{"a joint at 1e6 rad", joints, FaultField::ArmJointAngle},
                        Case{"the zero quaternion", zero_q, FaultField::ArmOrientation}, Case{"a NaN position", nan_x, FaultField::ArmPosition}}) {
    DYNAMIC_SECTION(c.what) {
      LoopRig rig;
      rig.cycles(5);
      REQUIRE(rig.snap().fault == LoopFault::None);
      const auto good = rig.snap().arm.pose.position;
      rig.fake_arm.sample = c.sample;
      rig.fake_arm.sample.receive_time_ns = 5;
      rig.cycle();
      const auto& s = rig.snap();
      REQUIRE(s.fault == LoopFault::BadSample);
      CHECK(s.fault_detail.device == DeviceKind::Arm);
      CHECK(s.fault_detail.field == c.field);
      CHECK(s.arm.pose.position == good);  // the implausible sample is not used
    }
  }
  SECTION("a quaternion off unit by less than 1e-3 is accepted") {
    LoopRig rig;
    rig.fake_arm.sample.pose.orientation = {1.0009, 0.0, 0.0, 0.0};
    rig.cycles(5);
    CHECK(rig.snap().fault == LoopFault::None);
  }
}

TEST_CASE("Tactile frames with counts beyond the sheet's or of another size are bad_sample", "[control][samples]") {
  auto settings = LoopRig::defaults();
  settings.samples.tactile_max_count = 200;
  settings.samples.tactile_rows = 8;
  settings.samples.tactile_cols = 20;
  SECTION("a count beyond max_count") {
    LoopRig rig(settings);
    rig.fake_tactile.sample.rows = 8;
    rig.fake_tactile.sample.cols = 20;
    rig.cycles(3);
    REQUIRE(rig.snap().fault == LoopFault::None);
    rig.fake_tactile.sample.fingertips[2][5] = 255;
    rig.cycle();
    CHECK(rig.snap().fault == LoopFault::BadSample);
    CHECK(rig.snap().fault_detail.device == DeviceKind::Tactile);
    CHECK(rig.snap().fault_detail.field == FaultField::TactileCount);
    CHECK(rig.snap().fault_detail.index == 2 * 16 + 5);
    CHECK(rig.snap().fault_detail.value == 255);
  }
  SECTION("a frame of another size than the sheet") {
    LoopRig rig(settings);
    rig.fake_tactile.sample.rows = 64;
    rig.fake_tactile.sample.cols = 20;
    rig.cycle();
    CHECK(rig.snap().fault == LoopFault::BadSample);
    CHECK(rig.snap().fault_detail.field == FaultField::TactileRows);
    CHECK(rig.snap().fault_detail.value == 64);
  }
}

TEST_CASE("Repeated hand write failures latch hand_link naming the write, after write_failure_cycles", "[control][samples]") {
  struct RefusingHand : graspd::mocks::FakeHand {
    using FakeHand::FakeHand;
    graspd::drivers::CycleStatus write(std::span<const double> command) noexcept override {
      (void)FakeHand::write(command);
      return refuse ? graspd::drivers::CycleStatus::InvalidCommand : graspd::drivers::CycleStatus::Ok;
    }
    bool refuse = false;
  };
  LoopRig rig;
  RefusingHand hand(rig.joints);
  hand.sample = rig.fake_hand.sample;
  rig.loop = std::make_unique<graspd::control::ControlLoop>(
      rig.hand.model, rig.stiffness, rig.torque_limits, *rig.hand.fingertip_cloud, LoopRig::defaults(),
      graspd::control::LoopDrivers{&hand, &rig.fake_tactile, &rig.fake_arm},
      graspd::control::LoopChannels{&rig.commands, &rig.forces, &rig.to_supervisor, &rig.to_worker, nullptr, &rig.recorder, nullptr});
  rig.cycles(3);
  hand.refuse = true;
  rig.cycles(9);
  CHECK(rig.snap().fault == LoopFault::None);  // 9 < 10
  rig.cycle();
  REQUIRE(rig.snap().fault == LoopFault::HandLink);
  CHECK(rig.snap().fault_detail.field == FaultField::HandWrite);
  CHECK(rig.snap().fault_detail.status == graspd::drivers::CycleStatus::InvalidCommand);
  CHECK(rig.snap().hand_write_failures == 10);
}

TEST_CASE("A motor that does not follow its command, or a free link that does not follow its motor, is a tracking fault naming the joint", "[control][samples]") {
  auto settings = LoopRig::defaults();
  settings.motor_tracking_error = 5 * kDeg;
  settings.link_tracking_error = 20 * kDeg;
  settings.tracking_time = 0.3;  // 300 cycles
  SECTION("motors frozen while the command moves") {
    LoopRig rig(settings);
    rig.send(HandMode::MoveTo, 1.2, 1.0);  // 1 rad/s: 5° of lag after 87 ms
    int cycles = 0;
    while (rig.snap().fault == LoopFault::None && cycles < 2000) {
      rig.cycle();
      ++cycles;
    }
    REQUIRE(rig.snap().fault == LoopFault::Tracking);
    CHECK(rig.snap().fault_detail.field == FaultField::MotorTracking);
    // The command leaves the motor at 1 rad/s: beyond 5° after ⌈0.0873 / 0.001⌉ = 88 cycles, then 300 in a row.
    CHECK(cycles >= 88 + 300 - 2);
    CHECK(cycles <= 88 + 300 + 2);
  }
  SECTION("links frozen while the motors follow (a joint that does not move)") {
    struct FollowingHand : graspd::mocks::FakeHand {
      using FakeHand::FakeHand;
      graspd::drivers::CycleStatus write(std::span<const double> command) noexcept override {
        for (std::size_t j = 0; j < command.size(); ++j) sample.motor_position[j] = command[j];
        return FakeHand::write(command);
      }
    };
    LoopRig rig(settings);
    FollowingHand hand(rig.joints);
    hand.sample = rig.fake_hand.sample;
    rig.loop = std::make_unique<graspd::control::ControlLoop>(
        rig.hand.model, rig.stiffness, rig.torque_limits, *rig.hand.fingertip_cloud, settings,
        graspd::control::LoopDrivers{&hand, &rig.fake_tactile, &rig.fake_arm},
        graspd::control::LoopChannels{&rig.commands, &rig.forces, &rig.to_supervisor, &rig.to_worker, nullptr, &rig.recorder, nullptr});
    rig.send(HandMode::MoveTo, 1.2, 1.0);
    rig.cycles(1000);
    REQUIRE(rig.snap().fault == LoopFault::Tracking);
    CHECK(rig.snap().fault_detail.field == FaultField::LinkTracking);
    CHECK(rig.snap().fault_detail.index == 1);  // the first flexion (abductions stay at their target)
  }
}

TEST_CASE("Checking samples and latching a bad_sample allocate nothing", "[control][samples][rt]") {
  LoopRig rig;
  rig.send(HandMode::MoveTo, 0.8, 1.0);
  rig.cycles(5);
  graspd::testing::AllocationGuard guard;
  rig.cycles(100);
  rig.fake_arm.sample.receive_time_ns = 5;
  rig.fake_arm.sample.pose.orientation = {0.0, 0.0, 0.0, 0.0};
  rig.cycles(100);
  REQUIRE(rig.snap().fault == LoopFault::BadSample);
  CHECK(guard.allocations() == 0);
}

TEST_CASE("After a late wake the loop gives stale links as long to catch up, then a link still stale is a fault", "[control][samples]") {
  LoopRig rig;
  rig.cycles(5);
  REQUIRE(rig.snap().fault == LoopFault::None);
  // The machine stalls 100 ms: the loop wakes 100 ms late, having missed 99 deadlines, and the
  // hand's stream has not caught up yet in that cycle.
  rig.now += 100'000'000;
  rig.fake_hand.status = graspd::drivers::CycleStatus::Stale;
  rig.loop->cycle(rig.now, 99, 100'000'000);
  rig.now += 1'000'000;
  CHECK(rig.snap().fault == LoopFault::None);  // the loop's lateness is not blamed on the hand
  rig.cycles(98);                               // still inside the 100 ms of grace
  CHECK(rig.snap().fault == LoopFault::None);
  rig.cycles(3);                                // past it, the hand still stale: hand_link
  REQUIRE(rig.snap().fault == LoopFault::HandLink);
  CHECK(rig.snap().fault_detail.status == graspd::drivers::CycleStatus::Stale);
  SECTION("a device fault is never deferred") {
    LoopRig other;
    other.cycles(5);
    other.now += 100'000'000;
    other.fake_hand.status = graspd::drivers::CycleStatus::Fault;
    other.loop->cycle(other.now, 99, 100'000'000);
    CHECK(other.snap().fault == LoopFault::HandLink);
    CHECK(other.snap().fault_detail.status == graspd::drivers::CycleStatus::Fault);
  }
}
