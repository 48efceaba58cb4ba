// Pa10Driver: TCP state in, queued commands out, on the driver's I/O thread.
#include "pa10_driver.hpp"

#include <cmath>

#include "drivers/plugin_abi.hpp"
#include "rt/monotonic_clock.hpp"
#include "transport/socket_fd.hpp"
#include "transport/stream_receive.hpp"

namespace graspd::drivers {
namespace {

// A unit quaternion and a finite position (1e-6 tolerance on the norm).
bool validPose(const WristPose& pose) noexcept {
  double norm2 = 0.0;
  for (double q : pose.orientation) {
    if (!std::isfinite(q)) return false;
    norm2 += q * q;
  }
  for (double x : pose.position)
    if (!std::isfinite(x)) return false;
  return std::fabs(norm2 - 1.0) < 1e-6;
}

wire::arm::Pose toWire(const WristPose& pose) noexcept { return {pose.position, pose.orientation}; }

ArmMode toMode(wire::arm::ArmMode mode) noexcept { return static_cast<ArmMode>(static_cast<std::uint8_t>(mode)); }

}  // namespace

LifecycleResult Pa10Driver::onConfigure(const DriverParameters& parameters) {
  link_ = transport::parseLinkSettings(parameters, 100);
  transport::requireHostPort(link_.endpoint);
  parameters.rejectUnused();
  return LifecycleResult::success();
}

LifecycleResult Pa10Driver::onActivate() {
  latest_.writeFromNonRt(ArmSample{});
  wire::arm::Command drained;
  while (commands_.tryPop(drained)) {
  }
  const transport::IoThread::StartResult io = io_.start("pa10_io", link_, [this](const std::atomic<bool>& running) { ioLoop(running); });
  if (!io.ok) return LifecycleResult::failure(io.report);
  return LifecycleResult::success("connecting to " + link_.endpoint + "; " + io.report);
}

LifecycleResult Pa10Driver::onDeactivate() {
  io_.stop();
  return LifecycleResult::success();
}

LifecycleResult Pa10Driver::onRecover() {
  device_.clearFault();
  return LifecycleResult::success();
}

LifecycleResult Pa10Driver::onShutdown() {
  io_.stop();
  return LifecycleResult::success();
}

CycleStatus Pa10Driver::read(ArmSample& out) noexcept {
  if (isActive()) (void)latest_.readFromRt(out);
  const CycleStatus status = device_.statusOf(isActive(), out.receive_time_ns, link_);
  return status == CycleStatus::Ok && out.mode == ArmMode::Fault ? CycleStatus::Fault : status;
}

CycleStatus Pa10Driver::enqueue(const wire::arm::Command& command) noexcept {
  if (!isActive()) return CycleStatus::Fault;
  if (!device_.connected()) return CycleStatus::Stale;
  return commands_.tryPush(command) ? CycleStatus::Ok : CycleStatus::Stale;
}

CycleStatus Pa10Driver::commandPose(const WristPose& pose, double max_speed, double max_angular_speed) noexcept {
  if (!validPose(pose) || !(max_speed > 0.0) || !(max_angular_speed > 0.0) || !std::isfinite(max_speed) ||
      !std::isfinite(max_angular_speed))
    return CycleStatus::InvalidCommand;
  scratch_.type = wire::arm::kTypePoseCommand;
  scratch_.pose = {toWire(pose), max_speed, max_angular_speed};
  return enqueue(scratch_);
}

CycleStatus Pa10Driver::commandTrajectory(std::span<const TrajectoryPoint> points) noexcept {
  if (points.empty() || points.size() > static_cast<std::size_t>(kMaxTrajectoryPoints)) return CycleStatus::InvalidCommand;
  double previous = -1.0;
  for (const auto& p : points) {
    if (!validPose(p.pose) || !std::isfinite(p.time_from_start) || p.time_from_start <= previous)
      return CycleStatus::InvalidCommand;
    previous = p.time_from_start;
  }
  scratch_.type = wire::arm::kTypeTrajectory;
  scratch_.trajectory.count = static_cast<int>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    scratch_.trajectory.waypoints[i] = {points[i].time_from_start, toWire(points[i].pose)};
  return enqueue(scratch_);
}

CycleStatus Pa10Driver::stop() noexcept {
  scratch_.type = wire::arm::kTypeStop;
  return enqueue(scratch_);
}

CycleStatus Pa10Driver::hold() noexcept {
  scratch_.type = wire::arm::kTypeHold;
  return enqueue(scratch_);
}

bool Pa10Driver::sendQueued(int fd, std::uint32_t& sent_on_connection) {
  wire::arm::Command command;
  while (commands_.tryPop(command)) {
    std::vector<std::uint8_t> bytes;
    // Numbered per connection, from 1 (docs/protocols.md): the arm acknowledges by that number.
    const std::uint32_t sequence = sent_on_connection + 1;
    switch (command.type) {
      case wire::arm::kTypePoseCommand: bytes = wire::arm::encodePoseCommand(sequence, command.pose); break;
      case wire::arm::kTypeTrajectory: bytes = wire::arm::encodeTrajectory(sequence, command.trajectory); break;
      case wire::arm::kTypeStop: bytes = wire::arm::encodeStop(sequence); break;
      default: bytes = wire::arm::encodeHold(sequence); break;
    }
    if (!transport::sendAll(fd, bytes, link_.connect_timeout_ms)) return false;
    sent_on_connection = sequence;
    counters_.add(CommandsSent);
  }
  return true;
}

void Pa10Driver::handleState(const wire::FrameView& frame, wire::DecodeCounters& counters) {
  wire::arm::ArmState state;
  if (!wire::arm::decodeArmState(frame, state, counters)) return;
  decoded_.pose = {state.pose.position, state.pose.orientation};
  std::copy(state.joints.begin(), state.joints.end(), decoded_.joints.begin());
  decoded_.mode = toMode(state.mode);
  decoded_.fault_code = state.fault_code;
  decoded_.command_sequence = state.command_sequence;
  decoded_.sequence = state.sequence;
  decoded_.receive_time_ns = rt::monotonicNowNs();
  // The fault's text before the sample that shows it: whoever sees the Fault reads its cause.
  if (state.mode == wire::arm::ArmMode::Fault && !device_.faultLatched())
    device_.latchFault("PA10 in mode " + std::string(toString(decoded_.mode)) + ", fault code " +
                       std::to_string(state.fault_code));  // until recover()
  latest_.writeFromNonRt(decoded_);
  device_.sampleArrived(decoded_.receive_time_ns);
  counters_.add(States);
}

bool Pa10Driver::serve(int fd, const std::atomic<bool>& running, wire::FrameDecoder& decoder) {
  std::vector<std::uint8_t> chunk(8 * 1024);
  decoder.reset();
  std::uint32_t sent_on_connection = 0;
  // A short wait: queued commands go out within ~2 ms.
  return transport::receiveStream(
      fd, running, 2, chunk, device_,
      [&](std::span<const std::uint8_t> bytes) {
        decoder.feed(bytes, [&](const wire::FrameView& frame) { handleState(frame, decoder.counters()); });
        for (std::size_t k = 0; k < wire::kDecodeErrorKinds; ++k) counters_.set(k, decoder.counters().errors[k]);
        counters_.set(MissedFrames, decoder.counters().missed_frames);
      },
      [&] { return sendQueued(fd, sent_on_connection); });
}

void Pa10Driver::ioLoop(const std::atomic<bool>& running) {
  const std::pair<std::string, int> address = transport::parseHostPort(link_.endpoint);
  wire::FrameDecoder decoder(wire::arm::kMagic, wire::arm::kMaxPayload);
  device_.run(
      running, link_, [&] { return transport::connectTcp(address.first, address.second, link_.connect_timeout_ms); },
      [&](int fd) { return serve(fd, running, decoder); });
}

DriverDiagnostics Pa10Driver::diagnostics() const {
  DriverDiagnostics d = device_.diagnostics(link_.endpoint);
  for (std::size_t k = 0; k < wire::kDecodeErrorKinds; ++k)
    d.decode_errors.emplace_back(wire::toString(static_cast<wire::DecodeError>(k)), counters_.get(k));
  d.decode_errors.emplace_back("missed_frames", counters_.get(MissedFrames));  // lost in sequence gaps
  d.counters.emplace_back("states", counters_.get(States));
  d.counters.emplace_back("commands_sent", counters_.get(CommandsSent));
  d.counters.emplace_back("connects", device_.connects());
  d.counters.emplace_back("disconnects", device_.disconnects());
  return d;
}

}  // namespace graspd::drivers

namespace {
std::unique_ptr<graspd::drivers::Driver> makePa10Driver(std::string_view kind) {
  if (kind == "arm") return std::make_unique<graspd::drivers::Pa10Driver>();
  return nullptr;
}
}  // namespace

GRASPD_DRIVER_PLUGIN(makePa10Driver)
