// Driver-side benchmarks (issue 10 targets): decoding a full tactile frame (< 2 µs) and one CAN
// status cycle (< 1 µs), and each driver's loop-side read()/write() (< 1 µs) — the drivers
// active against an in-process mock world, so the buffers are live.
#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

#include "drivers/arm_driver.hpp"
#include "drivers/hand_driver.hpp"
#include "drivers/tactile_driver.hpp"
#include "loader/plugin_loader.hpp"
#include "mocks/mock_world.hpp"
#include "wire/can_protocol.hpp"
#include "wire/tactile_protocol.hpp"

using namespace graspd;

namespace {

// Decode of one sensel frame of rows × cols through the stream decoder (CRC included).
void BM_DecodeTactileFrame(benchmark::State& state) {
  const int rows = static_cast<int>(state.range(0)), cols = static_cast<int>(state.range(1));
  std::vector<std::uint8_t> sensels(static_cast<std::size_t>(rows * cols));
  for (std::size_t i = 0; i < sensels.size(); ++i) sensels[i] = static_cast<std::uint8_t>(i * 31);
  wire::FrameDecoder decoder(wire::tactile::kMagic, wire::tactile::kMaxPayload);
  auto frame = std::make_unique<wire::tactile::SenselFrame>();
  std::uint32_t sequence = 0;
  std::vector<std::vector<std::uint8_t>> encoded;
  for (int i = 0; i < 64; ++i) encoded.push_back(wire::tactile::encodeSenselFrame(++sequence, 0, rows, cols, sensels));
  std::size_t next = 0;
  for (auto _ : state) {
    decoder.feed(encoded[next], [&](const wire::FrameView& view) { (void)wire::tactile::decodeSenselFrame(view, *frame, decoder.counters()); });
    next = (next + 1) % encoded.size();
    if (next == 0) decoder.reset();
    benchmark::DoNotOptimize(frame->sensels[0]);
  }
  state.SetLabel(std::to_string(rows) + "x" + std::to_string(cols) + " sensels");
}
BENCHMARK(BM_DecodeTactileFrame)->Args({8, 20})->Args({32, 32})->Args({64, 64});

// One DLR/HIT II status cycle: 15 frames (5 fingers × q, θ, τ) into the assembler.
void BM_DecodeCanStatusCycle(benchmark::State& state) {
  wire::can::CanIdMap map;
  wire::can::HandStatusAssembler assembler(map);
  std::vector<can_frame> frames;
  for (int cycle = 0; cycle < 2; ++cycle)
    for (int f = 0; f < 5; ++f)
      for (auto kind : {wire::can::StatusKind::JointPosition, wire::can::StatusKind::MotorPosition, wire::can::StatusKind::JointTorque}) {
        const std::array<double, 3> v = {0.1 * f, 0.2, -0.3};
        can_frame frame{};
        wire::can::encodeStatus(map, kind, f, v, static_cast<std::uint8_t>(cycle), 1, frame);
        frames.push_back(frame);
      }
  std::size_t half = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < 15; ++i) benchmark::DoNotOptimize(assembler.accept(frames[half * 15 + i]));
    half ^= 1;
  }
}
BENCHMARK(BM_DecodeCanStatusCycle);

// The three drivers active against one mock world, shared by the read/write benchmarks.
struct LiveDrivers {
  std::unique_ptr<mocks::MockWorld> world;
  loader::DriverHandle hand, arm, tactile;
  LiveDrivers() {
    mocks::WorldConfig config = mocks::loadWorldConfig(std::string(GRASPD_SOURCE_DIR) + "/config/sim/mock_world.yaml");
    config.endpoints.hand = "unix:/tmp/graspd-bench-hand-" + std::to_string(getpid()) + ".sock";
    world = std::make_unique<mocks::MockWorld>(config);
    world->start();
    const std::vector<std::string> dirs = loader::defaultPluginDirectories();
    hand = loader::DriverPlugin::load("dlr_hit2", dirs).create("hand");
    arm = loader::DriverPlugin::load("pa10", dirs).create("arm");
    tactile = loader::DriverPlugin::load("tekscan", dirs).create("tactile");
    (void)hand->configure({{"endpoint", world->handEndpoint()}});
    (void)arm->configure({{"endpoint", world->armEndpoint()}});
    (void)tactile->configure({{"endpoint", world->tactileEndpoint()}, {"regions", "2,0;2,4;2,8;2,12;2,16"}});
    for (auto* d : {hand.get(), arm.get(), tactile.get()}) (void)d->activate();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  static LiveDrivers& get() {
    static LiveDrivers live;
    return live;
  }
};

void BM_HandRead(benchmark::State& state) {
  auto& hand = static_cast<drivers::HandDriver&>(*LiveDrivers::get().hand);
  drivers::HandSample sample;
  for (auto _ : state) benchmark::DoNotOptimize(hand.read(sample));
}
BENCHMARK(BM_HandRead);

void BM_HandWrite(benchmark::State& state) {
  auto& hand = static_cast<drivers::HandDriver&>(*LiveDrivers::get().hand);
  std::vector<double> command(15, 0.2);
  for (auto _ : state) benchmark::DoNotOptimize(hand.write(command));
}
BENCHMARK(BM_HandWrite);

void BM_ArmRead(benchmark::State& state) {
  auto& arm = static_cast<drivers::ArmDriver&>(*LiveDrivers::get().arm);
  drivers::ArmSample sample;
  for (auto _ : state) benchmark::DoNotOptimize(arm.read(sample));
}
BENCHMARK(BM_ArmRead);

void BM_TactileRead(benchmark::State& state) {
  auto& tactile = static_cast<drivers::TactileDriver&>(*LiveDrivers::get().tactile);
  auto sample = std::make_unique<drivers::TactileSample>();
  for (auto _ : state) benchmark::DoNotOptimize(tactile.read(*sample));
}
BENCHMARK(BM_TactileRead);

}  // namespace

BENCHMARK_MAIN();
