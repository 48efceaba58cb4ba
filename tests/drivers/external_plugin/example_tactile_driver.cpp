// An example tactile driver written only against the installed graspd headers: it reports a
// constant pressure of `level` (a parameter) on every sensel of one fingertip.
#include "drivers/plugin_abi.hpp"
#include "drivers/tactile_driver.hpp"
#include "rt/monotonic_clock.hpp"

namespace {

class ExampleTactileDriver final : public graspd::drivers::TactileDriver {
 public:
  graspd::drivers::CycleStatus read(graspd::drivers::TactileSample& out) noexcept override {
    if (!isActive()) return graspd::drivers::CycleStatus::Fault;
    out.fingertip_count = 1;
    out.fingertips[0].fill(level_);
    out.receive_time_ns = graspd::rt::monotonicNowNs();
    return graspd::drivers::CycleStatus::Ok;
  }
  graspd::drivers::DriverDiagnostics diagnostics() const override { return {true, "example", {}, {}}; }

 protected:
  graspd::drivers::LifecycleResult onConfigure(const graspd::drivers::DriverParameters& p) override {
    level_ = static_cast<std::uint8_t>(p.integer("level", 7, 0, 255));
    p.rejectUnused();
    return graspd::drivers::LifecycleResult::success();
  }
  graspd::drivers::LifecycleResult onActivate() override { return graspd::drivers::LifecycleResult::success(); }
  graspd::drivers::LifecycleResult onDeactivate() override { return graspd::drivers::LifecycleResult::success(); }
  graspd::drivers::LifecycleResult onRecover() override { return graspd::drivers::LifecycleResult::success(); }
  graspd::drivers::LifecycleResult onShutdown() override { return graspd::drivers::LifecycleResult::success(); }

 private:
  std::uint8_t level_ = 7;
};

std::unique_ptr<graspd::drivers::Driver> makeExample(std::string_view kind) {
  if (kind == "tactile") return std::make_unique<ExampleTactileDriver>();
  return nullptr;
}

}  // namespace

GRASPD_DRIVER_PLUGIN(makeExample)
