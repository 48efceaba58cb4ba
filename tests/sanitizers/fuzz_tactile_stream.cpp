// libFuzzer target: arbitrary bytes, split arbitrarily, into the Tekscan stream decoder and its
// payload decoders. Must never crash, hang or read out of bounds; every frame it accepts must
// decode to sizes within the declared maxima.
#include <cstdlib>

#include "wire/tactile_protocol.hpp"

using namespace graspd::wire;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static FrameDecoder decoder(tactile::kMagic, tactile::kMaxPayload);
  static tactile::SenselFrame frame;
  decoder.reset();
  const std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
  for (std::size_t at = 0; at < size; at += chunk) {
    const std::size_t n = std::min(chunk, size - at);
    decoder.feed(std::span<const std::uint8_t>(data + at, n), [&](const FrameView& view) {
      if (view.payload.size() > tactile::kMaxPayload) std::abort();
      if (view.type == tactile::kTypeSenselFrame && tactile::decodeSenselFrame(view, frame, decoder.counters())) {
        if (frame.rows < 1 || frame.rows > tactile::kMaxRows || frame.cols < 1 || frame.cols > tactile::kMaxCols) std::abort();
        std::array<std::uint8_t, 16> region{};
        (void)tactile::extractRegion(frame, {frame.rows - 4, frame.cols - 4}, region);
      }
      tactile::BridgeStatus status;
      (void)tactile::decodeBridgeStatus(view, status, decoder.counters());
    });
  }
  return 0;
}
