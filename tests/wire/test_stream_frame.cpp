// The TCP framing: CRC-32 against its published check value and a bitwise reference, round
// trips, and every malformed case counted by kind, with the good frames around it recovered.
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "wire/crc32.hpp"
#include "wire/stream_frame.hpp"

using namespace graspd::wire;

namespace {

constexpr std::uint32_t kMagic = magicOf("TEST");

// CRC-32/ISO-HDLC bit by bit, straight from the polynomial: an independent reference.
std::uint32_t referenceCrc(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (auto b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::vector<std::uint8_t> frame(std::uint32_t sequence, std::vector<std::uint8_t> payload, std::uint8_t type = 1) {
  return encodeFrame(kMagic, type, sequence, payload);
}

struct Collected {
  std::vector<std::uint32_t> sequences;
  std::vector<std::vector<std::uint8_t>> payloads;
};

Collected feedAll(FrameDecoder& decoder, const std::vector<std::uint8_t>& bytes, std::size_t chunk = 0) {
  Collected c;
  auto on_frame = [&](const FrameView& f) {
    c.sequences.push_back(f.sequence);
    c.payloads.emplace_back(f.payload.begin(), f.payload.end());
  };
  if (chunk == 0) chunk = bytes.size();
  for (std::size_t at = 0; at < bytes.size(); at += chunk)
    decoder.feed(std::span<const std::uint8_t>(bytes.data() + at, std::min(chunk, bytes.size() - at)), on_frame);
  return c;
}

std::vector<std::uint8_t> concat(std::initializer_list<std::vector<std::uint8_t>> parts) {
  std::vector<std::uint8_t> all;
  for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

}  // namespace

TEST_CASE("crc32 is CRC-32/ISO-HDLC", "[wire]") {
  const std::vector<std::uint8_t> check = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK(crc32(check) == 0xCBF43926u);  // the catalogued check value
  std::vector<std::uint8_t> bytes(1000);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 7 + 3);
  CHECK(crc32(bytes) == referenceCrc(bytes));
  CHECK(crc32Continue(crc32(std::span(bytes).first(400)), std::span(bytes).subspan(400)) == crc32(bytes));
}

TEST_CASE("A frame's bytes are the documented layout", "[wire]") {
  const auto bytes = encodeFrame(magicOf("PA10"), 3, 0x01020304, std::vector<std::uint8_t>{0xAA, 0xBB});
  const std::vector<std::uint8_t> header = {'P', 'A', '1', '0', 1, 3, 0, 0, 0x04, 0x03, 0x02, 0x01, 2, 0, 0, 0, 0xAA, 0xBB};
  REQUIRE(bytes.size() == header.size() + 4);
  CHECK(std::equal(header.begin(), header.end(), bytes.begin()));
  const std::uint32_t crc = referenceCrc(header);
  CHECK(bytes[18] == (crc & 0xFF));
  CHECK(bytes[21] == (crc >> 24));
}

TEST_CASE("Frames round-trip in any split, byte by byte included", "[wire]") {
  const auto stream = concat({frame(1, {1, 2, 3}), frame(2, {}), frame(3, std::vector<std::uint8_t>(300, 9))});
  for (std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{20}, stream.size()}) {
    FrameDecoder decoder(kMagic, 512);
    const auto got = feedAll(decoder, stream, chunk);
    REQUIRE(got.sequences == std::vector<std::uint32_t>{1, 2, 3});
    CHECK(got.payloads[0] == std::vector<std::uint8_t>{1, 2, 3});
    CHECK(got.payloads[1].empty());
    CHECK(got.payloads[2].size() == 300);
    CHECK(decoder.counters().totalErrors() == 0);
  }
}

TEST_CASE("Each malformed case is counted by kind and the next good frame still decodes", "[wire]") {
  auto good_after = [](std::vector<std::uint8_t> bad, DecodeError kind) {
    FrameDecoder decoder(kMagic, 64);
    const auto got = feedAll(decoder, concat({frame(1, {5}), bad, frame(2, {6})}), 3);
    INFO(toString(kind));
    CHECK(decoder.counters().of(kind) >= 1);
    CHECK(got.payloads.back() == std::vector<std::uint8_t>{6});
    return decoder.counters();
  };
  SECTION("garbage between frames") { good_after({0x00, 0x13, 0x37, 0xFF}, DecodeError::BadMagic); }
  SECTION("wrong version") {
    auto bad = frame(7, {1});
    bad[4] = 2;
    good_after(bad, DecodeError::BadVersion);
  }
  SECTION("oversize length") {
    auto bad = frame(7, std::vector<std::uint8_t>(65, 1));  // one more than the maximum of 64
    good_after(bad, DecodeError::OversizeLength);
  }
  SECTION("bad CRC, payload bit flipped") {
    auto bad = frame(7, {1, 2, 3});
    bad[17] ^= 0x10;
    good_after(bad, DecodeError::BadCrc);
  }
  SECTION("a short (truncated) frame followed by a good one") {
    auto bad = frame(7, {1, 2, 3, 4, 5, 6});
    bad.resize(bad.size() - 5);
    // The truncated frame's length swallows the next frame's first bytes: its CRC fails, the
    // decoder resynchronises on the next magic.
    good_after(bad, DecodeError::BadCrc);
  }
}

TEST_CASE("Sequence gaps are counted once per gap with the frames lost", "[wire]") {
  FrameDecoder decoder(kMagic, 64);
  const auto got = feedAll(decoder, concat({frame(10, {}), frame(11, {}), frame(15, {}), frame(16, {})}));
  CHECK(got.sequences.size() == 4);  // gaps do not drop frames
  CHECK(decoder.counters().of(DecodeError::SequenceGap) == 1);
  CHECK(decoder.counters().missed_frames == 3);
  decoder.reset();  // a reconnect: the history starts again
  feedAll(decoder, frame(1, {}));
  CHECK(decoder.counters().of(DecodeError::SequenceGap) == 1);
}

TEST_CASE("A half frame at the end waits for its rest", "[wire]") {
  FrameDecoder decoder(kMagic, 64);
  const auto whole = frame(1, {1, 2, 3});
  auto got = feedAll(decoder, std::vector<std::uint8_t>(whole.begin(), whole.begin() + 10));
  CHECK(got.sequences.empty());
  got = feedAll(decoder, std::vector<std::uint8_t>(whole.begin() + 10, whole.end()));
  CHECK(got.sequences == std::vector<std::uint32_t>{1});
  CHECK(decoder.counters().totalErrors() == 0);
}

namespace {

// A frame laid out byte by byte as docs/protocols.md gives it (not through encodeFrame): magic,
// version 1, type, flags 0, sequence, length, payload, CRC-32 of all before, little-endian.
std::vector<std::uint8_t> handLaidFrame(std::uint32_t sequence) {
  std::vector<std::uint8_t> b = {'T', 'E', 'S', 'T', 1, 1, 0, 0};
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<std::uint8_t>(sequence >> (8 * k)));
  b.insert(b.end(), {1, 0, 0, 0, 0x5A});  // length 1, one payload byte
  const std::uint32_t crc = referenceCrc(b);
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<std::uint8_t>(crc >> (8 * k)));
  return b;
}

std::vector<std::uint8_t> laidSequence(std::initializer_list<std::uint32_t> sequences) {
  std::vector<std::uint8_t> bytes;
  for (const std::uint32_t s : sequences) {
    const auto f = handLaidFrame(s);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  return bytes;
}

}  // namespace

TEST_CASE("A sequence that wraps from 2^32 - 1 to 0 is the next frame, not a gap of 4.29e9", "[wire][frame]") {
  FrameDecoder decoder(kMagic, 64);
  const Collected c = feedAll(decoder, laidSequence({0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u}));
  CHECK(c.sequences == std::vector<std::uint32_t>{0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u});
  CHECK(decoder.counters().of(DecodeError::SequenceGap) == 0);
  CHECK(decoder.counters().missed_frames == 0);
}

TEST_CASE("A gap across the wrap counts the frames really skipped", "[wire][frame]") {
  FrameDecoder decoder(kMagic, 64);
  (void)feedAll(decoder, laidSequence({0xFFFFFFFDu, 2u}));  // skipped FFFFFFFE, FFFFFFFF, 0, 1
  CHECK(decoder.counters().of(DecodeError::SequenceGap) == 1);
  CHECK(decoder.counters().missed_frames == 4);
}

TEST_CASE("A repeated or older sequence number is counted as a repeat, dropped, and adds nothing to missed_frames", "[wire][frame]") {
  FrameDecoder decoder(kMagic, 64);
  const Collected c = feedAll(decoder, laidSequence({7u, 8u, 8u, 5u, 9u}));
  CHECK(c.sequences == std::vector<std::uint32_t>{7u, 8u, 9u});  // the repeat and the older frame not delivered
  CHECK(decoder.counters().of(DecodeError::SequenceRepeat) == 2);
  CHECK(decoder.counters().of(DecodeError::SequenceGap) == 0);
  CHECK(decoder.counters().missed_frames == 0);
}
