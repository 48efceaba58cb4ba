// DlrHit2Driver: CAN status in, motor commands out, on the driver's I/O thread.
#include "dlr_hit2_driver.hpp"

#include <cmath>
#include <linux/can/error.h>

#include <cerrno>
#include <cstdio>
#include <utility>

#include "drivers/plugin_abi.hpp"
#include "rt/monotonic_clock.hpp"
#include "transport/socket_fd.hpp"

namespace graspd::drivers {

namespace {

// The SocketCAN error classes set in an error frame's id (linux/can/error.h), by name.
std::string canErrorClassNames(std::uint32_t error_class) {
  static const std::pair<std::uint32_t, const char*> names_by_bit[] = {
      {CAN_ERR_TX_TIMEOUT, "tx_timeout"}, {CAN_ERR_LOSTARB, "lost_arbitration"}, {CAN_ERR_CRTL, "controller"},
      {CAN_ERR_PROT, "protocol_violation"}, {CAN_ERR_TRX, "transceiver"}, {CAN_ERR_ACK, "no_ack"},
      {CAN_ERR_BUSOFF, "bus_off"}, {CAN_ERR_BUSERROR, "bus_error"}, {CAN_ERR_RESTARTED, "restarted"}};
  std::string names;
  for (const auto& [bit, name] : names_by_bit)
    if ((error_class & bit) != 0) names += (names.empty() ? "" : ", ") + std::string(name);
  return names.empty() ? "no class bit" : names;
}

}  // namespace

LifecycleResult DlrHit2Driver::onConfigure(const DriverParameters& p) {
  link_ = transport::parseLinkSettings(p, 10);
  id_map_.fingers = static_cast<int>(p.integer("fingers", 5, 1, wire::can::kMaxFingers));
  auto id = [&](const char* key, std::uint32_t fallback) {
    return static_cast<std::uint32_t>(p.integer(key, fallback, 0, CAN_SFF_MASK));
  };
  id_map_.command_base = id("command_base", id_map_.command_base);
  id_map_.joint_position_base = id("joint_position_base", id_map_.joint_position_base);
  id_map_.motor_position_base = id("motor_position_base", id_map_.motor_position_base);
  id_map_.joint_torque_base = id("joint_torque_base", id_map_.joint_torque_base);
  id_map_.heartbeat = id("heartbeat_id", id_map_.heartbeat);
  id_map_.host_heartbeat = id("host_heartbeat_id", id_map_.host_heartbeat);
  id_map_.fault = id("fault_id", id_map_.fault);
  host_heartbeat_ms_ = static_cast<int>(p.integer("host_heartbeat_ms", 100, 1, 10'000));
  p.rejectUnused();
  if (const std::string error = wire::can::validateIdMap(id_map_); !error.empty())
    return LifecycleResult::failure("parameter id map: " + error);
  return LifecycleResult::success();
}

LifecycleResult DlrHit2Driver::onActivate() {
  latest_.writeFromNonRt(HandSample{});
  loop_command_ = MotorCommand{};
  command_.writeFromRt(loop_command_);
  transport::ConnectResult probe = transport::openCan(link_.endpoint);
  if (!probe.fd.valid() && link_.endpoint.rfind("unix:", 0) != 0)
    return LifecycleResult::failure(probe.error);  // a missing can0 will not appear by retrying
  probe.fd.close();
  const transport::IoThread::StartResult io = io_.start("dlr_hit2_io", link_, [this](const std::atomic<bool>& running) { ioLoop(running); });
  if (!io.ok) return LifecycleResult::failure(io.report);
  return LifecycleResult::success("streaming on " + link_.endpoint + "; " + io.report);
}

LifecycleResult DlrHit2Driver::onDeactivate() {
  io_.stop();
  return LifecycleResult::success();
}

LifecycleResult DlrHit2Driver::onRecover() {
  device_.clearFault();
  return LifecycleResult::success();
}

LifecycleResult DlrHit2Driver::onShutdown() {
  io_.stop();
  return LifecycleResult::success();
}

CycleStatus DlrHit2Driver::read(HandSample& out) noexcept {
  if (isActive()) (void)latest_.readFromRt(out);
  return device_.statusOf(isActive(), out.receive_time_ns, link_);
}

CycleStatus DlrHit2Driver::write(std::span<const double> motor_position) noexcept {
  if (!isActive()) return CycleStatus::Fault;
  if (static_cast<int>(motor_position.size()) != jointCount()) return CycleStatus::InvalidCommand;
  for (const double theta : motor_position)
    if (!std::isfinite(theta) || std::fabs(theta) > wire::can::kMaxScaled) return CycleStatus::InvalidCommand;
  std::copy(motor_position.begin(), motor_position.end(), loop_command_.theta.begin());
  ++loop_command_.sequence;
  command_.writeFromRt(loop_command_);
  if (device_.faultLatched()) return CycleStatus::Fault;
  return device_.connected() ? CycleStatus::Ok : CycleStatus::Stale;
}

void DlrHit2Driver::publishCycle(const wire::can::HandStatusCycle& cycle) {
  decoded_.joint_count = jointCount();
  for (int f = 0; f < cycle.fingers; ++f)
    for (int j = 0; j < wire::can::kJointsPerFinger; ++j) {
      const auto i = static_cast<std::size_t>(f * wire::can::kJointsPerFinger + j);
      const auto fi = static_cast<std::size_t>(f), ji = static_cast<std::size_t>(j);
      decoded_.joint_position[i] = cycle.joint_position[fi][ji];
      decoded_.motor_position[i] = cycle.motor_position[fi][ji];
      decoded_.joint_torque[i] = cycle.joint_torque[fi][ji];
    }
  ++decoded_.sequence;
  decoded_.receive_time_ns = rt::monotonicNowNs();
  latest_.writeFromNonRt(decoded_);
  device_.sampleArrived(decoded_.receive_time_ns);
  counters_.add(Cycles);
}

void DlrHit2Driver::handleFrame(const can_frame& frame, wire::can::HandStatusAssembler& assembler) {
  using wire::can::HandFrameEvent;
  counters_.add(Frames);
  switch (assembler.accept(frame)) {
    case HandFrameEvent::CycleComplete:
      publishCycle(assembler.lastCycle());
      break;
    case HandFrameEvent::Heartbeat:
      if (assembler.lastHeartbeat().state == wire::can::HandState::Fault)
        device_.latchFault("hand heartbeat reports fault, error " + std::to_string(assembler.lastHeartbeat().error));
      break;
    case HandFrameEvent::Fault: {
      const auto& fault = assembler.lastFault();
      device_.latchFault("hand fault frame: code " + std::to_string(fault.code) + " on " +
               (fault.finger == 0xFF ? std::string("the hand") : "finger " + std::to_string(fault.finger)) +
               " (detail " + std::to_string(fault.detail) + ")");
      break;
    }
    case HandFrameEvent::ErrorFrame: {
      char text[64];
      std::snprintf(text, sizeof text, "CAN error frame, class 0x%03x (", assembler.lastErrorClass());
      device_.latchFault(text + canErrorClassNames(assembler.lastErrorClass()) + ")");
      break;
    }
    default: break;
  }
  for (std::size_t k = 0; k < wire::can::kCanDecodeErrorKinds; ++k) counters_.set(k, assembler.counters().errors[k]);
}

bool DlrHit2Driver::sendFrame(int fd, const can_frame& frame) {
  if (transport::writeCanFrame(fd, frame)) return true;
  // A full send queue (EAGAIN on a Unix socket, ENOBUFS on a CAN interface) is not a lost link:
  // the frame is counted and dropped, and the next command replaces it.
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) {
    counters_.add(FramesDropped);
    return true;
  }
  return false;
}

bool DlrHit2Driver::sendCommand(int fd, const MotorCommand& command) {
  for (int f = 0; f < id_map_.fingers; ++f) {
    can_frame frame{};
    const std::span<const double, 3> theta(command.theta.data() + 3 * f, 3);
    if (!wire::can::encodeCommand(id_map_, f, theta, static_cast<std::uint8_t>(command.sequence),
                                  wire::can::kCommandEnable, frame) ||
        !sendFrame(fd, frame))
      return false;
  }
  counters_.add(CommandsSent);
  return true;
}

bool DlrHit2Driver::serve(int fd, const std::atomic<bool>& running, wire::can::HandStatusAssembler& assembler) {
  assembler.reset();
  bool received = false;
  MotorCommand command;
  std::uint32_t sent_sequence = 0;
  std::uint16_t heartbeat_counter = 0;
  std::int64_t next_heartbeat = 0;
  while (running.load()) {
    if (transport::waitReadable(fd, 1) < 0) return received;
    device_.ioLooked(rt::monotonicNowNs(), 1'000'000);
    can_frame frame{};
    transport::CanRead got = transport::CanRead::Nothing;
    while ((got = transport::readCanFrame(fd, frame)) != transport::CanRead::Nothing) {
      if (got == transport::CanRead::Gone) return received;
      if (got == transport::CanRead::ShortRecord) counters_.add(ShortRecords);
      if (got == transport::CanRead::LongRecord) counters_.add(LongRecords);
      if (got != transport::CanRead::Frame) continue;
      handleFrame(frame, assembler);
      received = true;
    }
    if (command_.readFromNonRt(command) && command.sequence != sent_sequence && command.sequence != 0) {
      if (!sendCommand(fd, command)) return received;
      sent_sequence = command.sequence;
    }
    const std::int64_t now = rt::monotonicNowNs();
    if (now >= next_heartbeat) {
      if (!sendFrame(fd, wire::can::encodeHostHeartbeat(id_map_, heartbeat_counter++))) return received;
      next_heartbeat = now + static_cast<std::int64_t>(host_heartbeat_ms_) * 1'000'000;
    }
  }
  return received;
}

void DlrHit2Driver::ioLoop(const std::atomic<bool>& running) {
  wire::can::HandStatusAssembler assembler(id_map_);
  device_.run(
      running, link_, [&] { return transport::openCan(link_.endpoint); }, [&](int fd) { return serve(fd, running, assembler); });
}

DriverDiagnostics DlrHit2Driver::diagnostics() const {
  DriverDiagnostics d = device_.diagnostics(link_.endpoint);
  for (std::size_t k = 0; k < wire::can::kCanDecodeErrorKinds; ++k)
    d.decode_errors.emplace_back(wire::can::toString(static_cast<wire::can::CanDecodeError>(k)), counters_.get(k));
  d.decode_errors.emplace_back("short_record", counters_.get(ShortRecords));
  d.decode_errors.emplace_back("long_record", counters_.get(LongRecords));
  d.counters.emplace_back("frames", counters_.get(Frames));
  d.counters.emplace_back("status_cycles", counters_.get(Cycles));
  d.counters.emplace_back("commands_sent", counters_.get(CommandsSent));
  d.counters.emplace_back("frames_dropped", counters_.get(FramesDropped));  // the send queue was full
  d.counters.emplace_back("connects", device_.connects());
  d.counters.emplace_back("disconnects", device_.disconnects());
  return d;
}

}  // namespace graspd::drivers

namespace {
std::unique_ptr<graspd::drivers::Driver> makeDlrHit2Driver(std::string_view kind) {
  if (kind == "hand") return std::make_unique<graspd::drivers::DlrHit2Driver>();
  return nullptr;
}
}  // namespace

GRASPD_DRIVER_PLUGIN(makeDlrHit2Driver)
