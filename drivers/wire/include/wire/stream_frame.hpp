// The framing of graspd's TCP protocols (PA10 control unit, Tekscan bridge; docs/protocols.md):
//
//   offset  size  field
//   0       4     magic     (ASCII, e.g. "PA10", "TKSC")
//   4       1     version   (kWireVersion; a receiver rejects any other)
//   5       1     type      (per protocol)
//   6       2     flags     (0; receivers ignore bits they do not know)
//   8       4     sequence  (per sender and connection, +1 per frame, wraps at 2³²)
//   12      4     length    (payload bytes, ≤ the protocol's maximum)
//   16      len   payload
//   16+len  4     CRC-32 of bytes 0 … 15+len (wire/crc32.hpp)
// all little-endian.
//
// FrameDecoder turns a TCP byte stream into frames: it accepts bytes in any split (a frame
// across many reads, many frames in one read), and on garbage it counts the error by kind and
// resynchronises on the next magic, one byte later. It never allocates after construction and
// never throws; the frame view it hands out is valid only during the callback.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace graspd::wire {

inline constexpr std::uint8_t kWireVersion = 1;
inline constexpr std::size_t kFrameHeaderBytes = 16;
inline constexpr std::size_t kFrameCrcBytes = 4;
inline constexpr std::size_t kFrameOverheadBytes = kFrameHeaderBytes + kFrameCrcBytes;

// Magic as the first four bytes on the wire.
constexpr std::uint32_t magicOf(const char (&text)[5]) {
  return static_cast<std::uint32_t>(static_cast<std::uint8_t>(text[0])) |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(text[1])) << 8 |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(text[2])) << 16 |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(text[3])) << 24;
}

// What can be wrong with received bytes. The first five are found by FrameDecoder, the rest by
// the protocol decoders on a frame that passed the CRC.
enum class DecodeError : std::uint8_t {
  BadMagic,        // bytes that do not start a frame (skipped one at a time)
  BadVersion,      // a frame of another protocol version
  OversizeLength,  // length beyond the protocol's maximum
  BadCrc,          // checksum mismatch
  SequenceGap,     // a frame's sequence is ahead of the previous + 1 (counted once per gap;
                   //   the frames skipped are added to missed_frames, modulo 2³²)
  UnknownType,     // a type this side does not know
  BadPayload,      // a payload whose length or contents do not fit its type
  SequenceRepeat,  // a frame whose sequence is the previous one's or older (more than 2³¹
                   //   behind, modulo 2³²): a repeat or a reordering, never a gap; the frame
                   //   is dropped (its data is not newer than what was delivered)
};
inline constexpr int kDecodeErrorKinds = 8;
const char* toString(DecodeError error) noexcept;

struct DecodeCounters {
  std::array<std::uint64_t, kDecodeErrorKinds> errors{};
  std::uint64_t frames = 0;          // frames that passed the framing checks
  std::uint64_t missed_frames = 0;   // frames lost in sequence gaps
  void count(DecodeError e) noexcept { ++errors[static_cast<std::size_t>(e)]; }
  std::uint64_t of(DecodeError e) const noexcept { return errors[static_cast<std::size_t>(e)]; }
  std::uint64_t totalErrors() const noexcept;
};

struct FrameView {
  std::uint8_t type = 0;
  std::uint16_t flags = 0;
  std::uint32_t sequence = 0;
  std::span<const std::uint8_t> payload;
};

// Writes one frame into out (at least kFrameOverheadBytes + payload.size() bytes). Returns the
// bytes written, 0 when out is too small.
std::size_t encodeFrame(std::uint32_t magic, std::uint8_t type, std::uint32_t sequence,
                        std::span<const std::uint8_t> payload, std::span<std::uint8_t> out) noexcept;
// The same, into a new vector (for senders that are not real-time).
std::vector<std::uint8_t> encodeFrame(std::uint32_t magic, std::uint8_t type, std::uint32_t sequence,
                                      std::span<const std::uint8_t> payload);

class FrameDecoder {
 public:
  // Allocates its buffer once: kFrameOverheadBytes + max_payload bytes.
  FrameDecoder(std::uint32_t magic, std::size_t max_payload);

  // Consumes bytes; calls on_frame(const FrameView&) for each complete, valid frame in order.
  template <typename OnFrame>
  void feed(std::span<const std::uint8_t> bytes, OnFrame&& on_frame) noexcept {
    while (!bytes.empty()) {
      const std::size_t room = buffer_.size() - used_;
      const std::size_t take = bytes.size() < room ? bytes.size() : room;
      appendBytes(bytes.first(take));
      bytes = bytes.subspan(take);
      FrameView frame;
      while (nextFrame(frame)) {
        on_frame(frame);
        consumeFrame();
      }
    }
  }

  // Forget a partial frame and the sequence history (after a reconnect).
  void reset() noexcept;
  const DecodeCounters& counters() const noexcept { return counters_; }
  DecodeCounters& counters() noexcept { return counters_; }
  std::size_t maxPayload() const noexcept { return max_payload_; }

 private:
  void appendBytes(std::span<const std::uint8_t> bytes) noexcept;
  // Skips garbage; true when a whole valid frame starts the buffer (frame filled in).
  bool nextFrame(FrameView& frame) noexcept;
  void consumeFrame() noexcept;
  void dropFront(std::size_t count) noexcept;

  std::uint32_t magic_;
  std::size_t max_payload_;
  std::vector<std::uint8_t> buffer_;
  std::size_t used_ = 0;
  std::size_t frame_bytes_ = 0;  // size of the frame nextFrame() found
  bool have_sequence_ = false;
  std::uint32_t last_sequence_ = 0;
  DecodeCounters counters_;
};

}  // namespace graspd::wire
