// TekscanDriver: the Tekscan Windows bridge over TCP (docs/protocols.md, "Tekscan bridge").
// Its I/O thread connects (with back-off), decodes sensel frames and bridge status, cuts each
// fingertip's 4 × 4 region out of the frame and publishes the sample in a latest-value buffer;
// the loop's read() copies the newest one.
//
// Parameters: endpoint (host:port), regions ("row,col;row,col;…", one per fingertip, the top-left
// sensel of its 4 × 4 region), stale_after_ms (default 50), connect_timeout_ms,
// reconnect_initial_ms, reconnect_max_ms.
// read(): Ok while the newest frame is younger than stale_after_ms; Stale when older or never
// received (disconnected, silent); Fault after the bridge reported a non-ok state, until
// recover(), or when the driver is not active.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "drivers/tactile_driver.hpp"
#include "rt/triple_buffer.hpp"
#include "transport/device_link.hpp"
#include "transport/io_thread.hpp"
#include "transport/link_settings.hpp"
#include "wire/tactile_protocol.hpp"

namespace graspd::drivers {

class TekscanDriver final : public TactileDriver {
 public:
  [[nodiscard]] CycleStatus read(TactileSample& out) noexcept override;
  DriverDiagnostics diagnostics() const override;

 protected:
  LifecycleResult onConfigure(const DriverParameters& parameters) override;
  LifecycleResult onActivate() override;
  LifecycleResult onDeactivate() override;
  LifecycleResult onRecover() override;
  LifecycleResult onShutdown() override;

 private:
  enum Counter : std::size_t { Frames = wire::kDecodeErrorKinds, RegionOutside, MissedFrames, CounterCount };
  void ioLoop(const std::atomic<bool>& running);
  bool serve(int fd, const std::atomic<bool>& running, wire::FrameDecoder& decoder);  // true: data came
  void handleFrame(const wire::FrameView& frame, wire::DecodeCounters& counters);

  transport::LinkSettings link_;
  std::vector<wire::tactile::FingertipRegion> regions_;
  rt::ToRtBuffer<TactileSample> latest_;
  TactileSample decoded_;  // I/O thread's working copy
  wire::tactile::SenselFrame frame_;
  transport::DeviceLink device_;
  transport::PublishedCounters<CounterCount> counters_;
  transport::IoThread io_;
};

}  // namespace graspd::drivers
