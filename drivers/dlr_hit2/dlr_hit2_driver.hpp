// DlrHit2Driver: the DLR/HIT II hand over CAN (docs/protocols.md, "DLR/HIT II over CAN"), on
// SocketCAN raw (endpoint "can0") or on a SOCK_SEQPACKET Unix socket carrying struct can_frame
// records (endpoint "unix:/path": mock_world and machines without vcan) — the same encoder,
// decoder and I/O code either way.
//
// The I/O thread assembles status cycles into HandSamples (latest-value buffer to the loop),
// sends the loop's newest motor command as one command frame per finger, sends the host
// heartbeat, and latches faults: a hand heartbeat in state fault, a fault frame, a SocketCAN
// error frame. A lost Unix link is reconnected with back-off. A SEQPACKET record of another size
// than struct can_frame is counted (short_record, long_record) and dropped.
//
// Parameters: endpoint, fingers (default 5; 3 joints each), stale_after_ms (default 10),
// io_silent_after_ms, io_priority, io_realtime (transport/link_settings.hpp),
// host_heartbeat_ms (default 100), command_base, joint_position_base, motor_position_base,
// joint_torque_base, heartbeat_id, host_heartbeat_id, fault_id (the id map, defaults in
// wire/can_protocol.hpp), connect_timeout_ms, reconnect_initial_ms, reconnect_max_ms.
// read(): Ok while the newest complete cycle is younger than stale_after_ms, Stale otherwise,
// Fault while a fault is latched or the driver is not active. write(): InvalidCommand for the
// wrong count, a non-finite angle or one beyond ±3.2767 rad (the wire range), nothing sent;
// while a fault is latched it returns Fault but still passes the command on, so the loop's
// safe-state command reaches the hand; Stale while the link is down.
#pragma once

#include <atomic>
#include <string>

#include "drivers/hand_driver.hpp"
#include "rt/triple_buffer.hpp"
#include "transport/device_link.hpp"
#include "transport/io_thread.hpp"
#include "transport/link_settings.hpp"
#include "wire/can_protocol.hpp"

namespace graspd::drivers {

class DlrHit2Driver final : public HandDriver {
 public:
  int jointCount() const noexcept override { return id_map_.fingers * wire::can::kJointsPerFinger; }
  [[nodiscard]] CycleStatus read(HandSample& out) noexcept override;
  [[nodiscard]] CycleStatus write(std::span<const double> motor_position) noexcept override;
  DriverDiagnostics diagnostics() const override;

 protected:
  LifecycleResult onConfigure(const DriverParameters& parameters) override;
  LifecycleResult onActivate() override;
  LifecycleResult onDeactivate() override;
  LifecycleResult onRecover() override;
  LifecycleResult onShutdown() override;

 private:
  struct MotorCommand {
    std::uint32_t sequence = 0;  // 0: none yet
    std::array<double, kMaxHandJoints> theta{};
  };
  enum Counter : std::size_t {
    CommandsSent = wire::can::kCanDecodeErrorKinds, Cycles, Frames, ShortRecords, LongRecords, FramesDropped, CounterCount
  };
  void ioLoop(const std::atomic<bool>& running);
  bool serve(int fd, const std::atomic<bool>& running, wire::can::HandStatusAssembler& assembler);  // true: frames came
  void handleFrame(const can_frame& frame, wire::can::HandStatusAssembler& assembler);
  void publishCycle(const wire::can::HandStatusCycle& cycle);
  bool sendCommand(int fd, const MotorCommand& command);
  bool sendFrame(int fd, const can_frame& frame);  // false: the link is gone (a full queue is not)

  transport::LinkSettings link_;
  wire::can::CanIdMap id_map_;
  int host_heartbeat_ms_ = 100;
  rt::ToRtBuffer<HandSample> latest_;
  rt::FromRtBuffer<MotorCommand> command_;
  MotorCommand loop_command_;  // loop side
  HandSample decoded_;         // I/O side
  transport::DeviceLink device_;
  transport::PublishedCounters<CounterCount> counters_;
  transport::IoThread io_;
};

}  // namespace graspd::drivers
