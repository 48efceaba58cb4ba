// In-process fake drivers for the control loop's tests and benchmarks: each returns the sample
// its owner set and records what the loop wrote, with the status the owner chose. No threads,
// no sockets; per-cycle calls are as real-time safe as the real drivers' (copies only).
#pragma once

#include <vector>

#include "drivers/arm_driver.hpp"
#include "drivers/hand_driver.hpp"
#include "drivers/tactile_driver.hpp"

namespace graspd::mocks {

template <class Base>
class FakeLifecycle : public Base {
 public:
  drivers::DriverDiagnostics diagnostics() const override { return {}; }

 protected:
  drivers::LifecycleResult onConfigure(const drivers::DriverParameters&) override { return drivers::LifecycleResult::success(); }
  drivers::LifecycleResult onActivate() override { return drivers::LifecycleResult::success(); }
  drivers::LifecycleResult onDeactivate() override { return drivers::LifecycleResult::success(); }
  drivers::LifecycleResult onRecover() override { return drivers::LifecycleResult::success(); }
  drivers::LifecycleResult onShutdown() override { return drivers::LifecycleResult::success(); }
};

class FakeHand : public FakeLifecycle<drivers::HandDriver> {
 public:
  explicit FakeHand(int joints) {
    sample.joint_count = joints;
    sample.receive_time_ns = 1;
  }
  int jointCount() const noexcept override { return sample.joint_count; }
  drivers::CycleStatus read(drivers::HandSample& out) noexcept override {
    out = sample;
    return status;
  }
  drivers::CycleStatus write(std::span<const double> motor_position) noexcept override {
    last_command.assign(motor_position.begin(), motor_position.end());
    ++writes;
    return drivers::CycleStatus::Ok;
  }
  drivers::HandSample sample;
  drivers::CycleStatus status = drivers::CycleStatus::Ok;
  std::vector<double> last_command = std::vector<double>(drivers::kMaxHandJoints, 0.0);
  int writes = 0;
};

class FakeTactile : public FakeLifecycle<drivers::TactileDriver> {
 public:
  explicit FakeTactile(int fingertips) { sample.fingertip_count = fingertips; }
  drivers::CycleStatus read(drivers::TactileSample& out) noexcept override {
    ++sample.sequence;  // a new frame every cycle
    sample.receive_time_ns += 1000;
    out = sample;
    return status;
  }
  // Presses fingertip f with every sensel at `value` (raw), or releases it (value 0).
  void press(int f, std::uint8_t value) { sample.fingertips[static_cast<std::size_t>(f)].fill(value); }
  drivers::TactileSample sample;
  drivers::CycleStatus status = drivers::CycleStatus::Ok;
};

class FakeArm : public FakeLifecycle<drivers::ArmDriver> {
 public:
  drivers::CycleStatus read(drivers::ArmSample& out) noexcept override {
    out = sample;
    return status;
  }
  drivers::CycleStatus commandPose(const drivers::WristPose& pose, double, double) noexcept override {
    sample.pose = pose;
    return drivers::CycleStatus::Ok;
  }
  drivers::CycleStatus commandTrajectory(std::span<const drivers::TrajectoryPoint>) noexcept override {
    return drivers::CycleStatus::Ok;
  }
  drivers::CycleStatus stop() noexcept override { return drivers::CycleStatus::Ok; }
  drivers::CycleStatus hold() noexcept override { return drivers::CycleStatus::Ok; }
  drivers::ArmSample sample;
  drivers::CycleStatus status = drivers::CycleStatus::Ok;
};

}  // namespace graspd::mocks
