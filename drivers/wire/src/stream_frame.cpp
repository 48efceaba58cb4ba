// Frame encoding and the resynchronising stream decoder (see the header).
#include "wire/stream_frame.hpp"

#include <cstring>

#include "wire/byte_order.hpp"
#include "wire/crc32.hpp"

namespace graspd::wire {

const char* toString(DecodeError error) noexcept {
  switch (error) {
    case DecodeError::BadMagic: return "bad_magic";
    case DecodeError::BadVersion: return "bad_version";
    case DecodeError::OversizeLength: return "oversize_length";
    case DecodeError::BadCrc: return "bad_crc";
    case DecodeError::SequenceGap: return "sequence_gap";
    case DecodeError::UnknownType: return "unknown_type";
    case DecodeError::BadPayload: return "bad_payload";
    case DecodeError::SequenceRepeat: return "sequence_repeat";
  }
  return "unknown";
}

std::uint64_t DecodeCounters::totalErrors() const noexcept {
  std::uint64_t total = 0;
  for (const auto count : errors) total += count;
  return total;
}

std::size_t encodeFrame(std::uint32_t magic, std::uint8_t type, std::uint32_t sequence,
                        std::span<const std::uint8_t> payload, std::span<std::uint8_t> out) noexcept {
  const std::size_t total = kFrameOverheadBytes + payload.size();
  if (out.size() < total) return 0;
  std::uint8_t* p = out.data();
  putLe<std::uint32_t>(p, magic);
  p[4] = kWireVersion;
  p[5] = type;
  putLe<std::uint16_t>(p + 6, 0);
  putLe<std::uint32_t>(p + 8, sequence);
  putLe<std::uint32_t>(p + 12, static_cast<std::uint32_t>(payload.size()));
  if (!payload.empty()) std::memcpy(p + kFrameHeaderBytes, payload.data(), payload.size());
  const std::uint32_t crc = crc32(out.first(kFrameHeaderBytes + payload.size()));
  putLe<std::uint32_t>(p + kFrameHeaderBytes + payload.size(), crc);
  return total;
}

std::vector<std::uint8_t> encodeFrame(std::uint32_t magic, std::uint8_t type, std::uint32_t sequence,
                                      std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> out(kFrameOverheadBytes + payload.size());
  encodeFrame(magic, type, sequence, payload, out);
  return out;
}

FrameDecoder::FrameDecoder(std::uint32_t magic, std::size_t max_payload)
    : magic_(magic), max_payload_(max_payload), buffer_(kFrameOverheadBytes + max_payload) {}

void FrameDecoder::reset() noexcept {
  used_ = 0;
  frame_bytes_ = 0;
  have_sequence_ = false;
}

void FrameDecoder::appendBytes(std::span<const std::uint8_t> bytes) noexcept {
  std::memcpy(buffer_.data() + used_, bytes.data(), bytes.size());
  used_ += bytes.size();
}

void FrameDecoder::dropFront(std::size_t count) noexcept {
  std::memmove(buffer_.data(), buffer_.data() + count, used_ - count);
  used_ -= count;
}

bool FrameDecoder::nextFrame(FrameView& frame) noexcept {
  while (used_ >= 4) {
    const std::uint8_t* p = buffer_.data();
    if (getLe<std::uint32_t>(p) != magic_) {
      // Skip to the next byte that could start the magic, counting the garbage once per run.
      std::size_t skip = 1;
      while (skip < used_ && p[skip] != static_cast<std::uint8_t>(magic_ & 0xFF)) ++skip;
      counters_.count(DecodeError::BadMagic);
      dropFront(skip);
      continue;
    }
    if (used_ < kFrameHeaderBytes) return false;
    if (p[4] != kWireVersion) {
      counters_.count(DecodeError::BadVersion);
      dropFront(1);
      continue;
    }
    const std::uint32_t length = getLe<std::uint32_t>(p + 12);
    if (length > max_payload_) {
      counters_.count(DecodeError::OversizeLength);
      dropFront(1);
      continue;
    }
    const std::size_t total = kFrameOverheadBytes + length;
    if (used_ < total) return false;
    const std::uint32_t crc = getLe<std::uint32_t>(p + kFrameHeaderBytes + length);
    if (crc != crc32(std::span<const std::uint8_t>(p, kFrameHeaderBytes + length))) {
      counters_.count(DecodeError::BadCrc);
      dropFront(1);
      continue;
    }
    frame.type = p[5];
    frame.flags = getLe<std::uint16_t>(p + 6);
    frame.sequence = getLe<std::uint32_t>(p + 8);
    frame.payload = std::span<const std::uint8_t>(p + kFrameHeaderBytes, length);
    if (have_sequence_ && frame.sequence != static_cast<std::uint32_t>(last_sequence_ + 1)) {
      // Unsigned 32-bit arithmetic: 0xFFFFFFFF → 0 is the next frame, not a gap of 2³² − 1.
      const std::uint32_t skipped = frame.sequence - last_sequence_ - 1u;
      if (frame.sequence == last_sequence_ || skipped >= 0x8000'0000u) {
        // Not newer than what was delivered: dropped, and the sequence stays where it was.
        counters_.count(DecodeError::SequenceRepeat);
        dropFront(total);
        continue;
      } else {
        counters_.count(DecodeError::SequenceGap);
        counters_.missed_frames += skipped;
      }
    }
    have_sequence_ = true;
    last_sequence_ = frame.sequence;
    ++counters_.frames;
    frame_bytes_ = total;
    return true;
  }
  return false;
}

void FrameDecoder::consumeFrame() noexcept {
  dropFront(frame_bytes_);
  frame_bytes_ = 0;
}

}  // namespace graspd::wire
