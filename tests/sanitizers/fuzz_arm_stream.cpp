// libFuzzer target: arbitrary bytes into the PA10 stream decoder, as state (graspd's side) and as
// commands (the arm's side). Accepted frames must hold finite numbers only.
#include <cmath>
#include <cstdlib>

#include "wire/arm_protocol.hpp"

using namespace graspd::wire;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static FrameDecoder decoder(arm::kMagic, arm::kMaxPayload);
  decoder.reset();
  const std::size_t chunk = size > 0 ? 1 + data[0] % 97 : 1;
  for (std::size_t at = 0; at < size; at += chunk) {
    decoder.feed(std::span<const std::uint8_t>(data + at, std::min(chunk, size - at)), [&](const FrameView& view) {
      arm::ArmState state;
      if (arm::decodeArmState(view, state, decoder.counters()))
        for (double v : state.joints)
          if (!std::isfinite(v)) std::abort();
      arm::Command command;
      if (arm::decodeCommand(view, command, decoder.counters()) && command.type == arm::kTypeTrajectory &&
          (command.trajectory.count < 1 || command.trajectory.count > arm::kMaxWaypoints))
        std::abort();
    });
  }
  return 0;
}
