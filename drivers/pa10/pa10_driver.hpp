// Pa10Driver: the PA10 control unit over TCP (docs/protocols.md, "PA10"). The I/O thread
// connects (with back-off), decodes arm state frames into a latest-value buffer and sends the
// commands the sequencer queued (an SPSC queue: commands are never replayed after a reconnect —
// a command made while disconnected is refused with Stale).
//
// Parameters: endpoint (host:port), stale_after_ms (default 100), connect_timeout_ms,
// reconnect_initial_ms, reconnect_max_ms, io_silent_after_ms, io_priority, io_realtime
// (transport/link_settings.hpp). Commands are numbered from 1 on every new connection.
// read(): Ok while the newest state is younger than stale_after_ms, Stale otherwise, Fault when
// the arm's mode is fault or the driver is not active. Commands: Ok when queued, Stale when not
// connected or the queue is full, InvalidCommand for a non-finite or non-unit pose, a speed ≤ 0
// or a trajectory of 0 or more than 32 points or with decreasing times.
#pragma once

#include <atomic>
#include <string>

#include "drivers/arm_driver.hpp"
#include "rt/spsc_queue.hpp"
#include "rt/triple_buffer.hpp"
#include "transport/device_link.hpp"
#include "transport/io_thread.hpp"
#include "transport/link_settings.hpp"
#include "wire/arm_protocol.hpp"

namespace graspd::drivers {

class Pa10Driver final : public ArmDriver {
 public:
  [[nodiscard]] CycleStatus read(ArmSample& out) noexcept override;
  [[nodiscard]] CycleStatus commandPose(const WristPose& pose, double max_speed, double max_angular_speed) noexcept override;
  [[nodiscard]] CycleStatus commandTrajectory(std::span<const TrajectoryPoint> points) noexcept override;
  [[nodiscard]] CycleStatus stop() noexcept override;
  [[nodiscard]] CycleStatus hold() noexcept override;
  DriverDiagnostics diagnostics() const override;

 protected:
  LifecycleResult onConfigure(const DriverParameters& parameters) override;
  LifecycleResult onActivate() override;
  LifecycleResult onDeactivate() override;
  LifecycleResult onRecover() override;
  LifecycleResult onShutdown() override;

 private:
  enum Counter : std::size_t { States = wire::kDecodeErrorKinds, CommandsSent, MissedFrames, CounterCount };
  CycleStatus enqueue(const wire::arm::Command& command) noexcept;
  void ioLoop(const std::atomic<bool>& running);
  bool serve(int fd, const std::atomic<bool>& running, wire::FrameDecoder& decoder);  // true: data came
  void handleState(const wire::FrameView& frame, wire::DecodeCounters& counters);
  bool sendQueued(int fd, std::uint32_t& sent_on_connection);

  transport::LinkSettings link_;
  rt::ToRtBuffer<ArmSample> latest_;
  rt::SpscQueue<wire::arm::Command, 8> commands_;
  wire::arm::Command scratch_;  // the caller's command being built (caller thread only)
  ArmSample decoded_;  // I/O thread's working copy
  transport::DeviceLink device_;
  transport::PublishedCounters<CounterCount> counters_;
  transport::IoThread io_;
};

}  // namespace graspd::drivers
