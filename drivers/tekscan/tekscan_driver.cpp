// TekscanDriver: TCP receive and decode on the I/O thread, latest value to the loop.
#include "tekscan_driver.hpp"

#include <sstream>

#include "drivers/plugin_abi.hpp"
#include "rt/monotonic_clock.hpp"
#include "transport/socket_fd.hpp"
#include "transport/stream_receive.hpp"

namespace graspd::drivers {
namespace {

std::vector<wire::tactile::FingertipRegion> parseRegions(const std::string& text) {
  std::vector<wire::tactile::FingertipRegion> regions;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ';')) {
    wire::tactile::FingertipRegion r;
    char comma = 0;
    std::stringstream one(item);
    if (!(one >> r.row0 >> comma >> r.col0) || comma != ',' || r.row0 < 0 || r.col0 < 0 ||
        r.row0 + 4 > wire::tactile::kMaxRows || r.col0 + 4 > wire::tactile::kMaxCols)
      throw ParameterError("regions: expected 'row,col;row,col;…' with 0 ≤ row, col ≤ 60, got '" + text + "'");
    regions.push_back(r);
  }
  if (regions.empty() || regions.size() > kMaxFingertips)
    throw ParameterError("regions: expected 1.." + std::to_string(kMaxFingertips) + " fingertip regions, got '" + text + "'");
  return regions;
}

}  // namespace

LifecycleResult TekscanDriver::onConfigure(const DriverParameters& parameters) {
  link_ = transport::parseLinkSettings(parameters, 50);
  transport::requireHostPort(link_.endpoint);
  regions_ = parseRegions(parameters.requiredText("regions"));
  parameters.rejectUnused();
  return LifecycleResult::success();
}

LifecycleResult TekscanDriver::onActivate() {
  latest_.writeFromNonRt(TactileSample{});
  const transport::IoThread::StartResult io = io_.start("tekscan_io", link_, [this](const std::atomic<bool>& running) { ioLoop(running); });
  if (!io.ok) return LifecycleResult::failure(io.report);
  return LifecycleResult::success("connecting to " + link_.endpoint + "; " + io.report);
}

LifecycleResult TekscanDriver::onDeactivate() {
  io_.stop();
  return LifecycleResult::success();
}

LifecycleResult TekscanDriver::onRecover() {
  device_.clearFault();
  return LifecycleResult::success();
}

LifecycleResult TekscanDriver::onShutdown() {
  io_.stop();
  return LifecycleResult::success();
}

CycleStatus TekscanDriver::read(TactileSample& out) noexcept {
  if (isActive()) (void)latest_.readFromRt(out);
  return device_.statusOf(isActive(), out.receive_time_ns, link_);
}

void TekscanDriver::handleFrame(const wire::FrameView& frame, wire::DecodeCounters& counters) {
  if (frame.type == wire::tactile::kTypeBridgeStatus) {
    wire::tactile::BridgeStatus status;
    if (wire::tactile::decodeBridgeStatus(frame, status, counters) && status.state != wire::tactile::BridgeState::Ok)
      device_.latchFault(std::string("Tekscan bridge reports ") + wire::tactile::toString(status.state) + " (detail " +
               std::to_string(status.detail) + ")");
    return;
  }
  if (!wire::tactile::decodeSenselFrame(frame, frame_, counters)) return;
  decoded_.fingertip_count = static_cast<int>(regions_.size());
  for (std::size_t f = 0; f < regions_.size(); ++f)
    if (!wire::tactile::extractRegion(frame_, regions_[f], decoded_.fingertips[f])) {
      counters_.add(RegionOutside);
      return;
    }
  decoded_.rows = frame_.rows;
  decoded_.cols = frame_.cols;
  std::copy_n(frame_.sensels.begin(), static_cast<std::size_t>(frame_.rows * frame_.cols), decoded_.sensels.begin());
  decoded_.bridge_time_ns = frame_.bridge_time_ns;
  decoded_.sequence = frame_.sequence;
  decoded_.receive_time_ns = rt::monotonicNowNs();
  latest_.writeFromNonRt(decoded_);
  device_.sampleArrived(decoded_.receive_time_ns);
  counters_.add(Frames);
}

bool TekscanDriver::serve(int fd, const std::atomic<bool>& running, wire::FrameDecoder& decoder) {
  std::vector<std::uint8_t> chunk(16 * 1024);
  decoder.reset();
  return transport::receiveStream(
      fd, running, 20, chunk, device_,
      [&](std::span<const std::uint8_t> bytes) {
        decoder.feed(bytes, [&](const wire::FrameView& frame) { handleFrame(frame, decoder.counters()); });
        for (std::size_t k = 0; k < wire::kDecodeErrorKinds; ++k) counters_.set(k, decoder.counters().errors[k]);
        counters_.set(MissedFrames, decoder.counters().missed_frames);
      },
      [] { return true; });
}

void TekscanDriver::ioLoop(const std::atomic<bool>& running) {
  const std::pair<std::string, int> address = transport::parseHostPort(link_.endpoint);
  wire::FrameDecoder decoder(wire::tactile::kMagic, wire::tactile::kMaxPayload);
  device_.run(
      running, link_, [&] { return transport::connectTcp(address.first, address.second, link_.connect_timeout_ms); },
      [&](int fd) { return serve(fd, running, decoder); });
}

DriverDiagnostics TekscanDriver::diagnostics() const {
  DriverDiagnostics d = device_.diagnostics(link_.endpoint);
  for (std::size_t k = 0; k < wire::kDecodeErrorKinds; ++k)
    d.decode_errors.emplace_back(wire::toString(static_cast<wire::DecodeError>(k)), counters_.get(k));
  d.decode_errors.emplace_back("missed_frames", counters_.get(MissedFrames));  // lost in sequence gaps
  d.decode_errors.emplace_back("region_outside_frame", counters_.get(RegionOutside));
  d.counters.emplace_back("frames", counters_.get(Frames));
  d.counters.emplace_back("connects", device_.connects());
  d.counters.emplace_back("disconnects", device_.disconnects());
  return d;
}

}  // namespace graspd::drivers

namespace {
std::unique_ptr<graspd::drivers::Driver> makeTekscanDriver(std::string_view kind) {
  if (kind == "tactile") return std::make_unique<graspd::drivers::TekscanDriver>();
  return nullptr;
}
}  // namespace

GRASPD_DRIVER_PLUGIN(makeTekscanDriver)
