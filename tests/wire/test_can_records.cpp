// CAN records on a SOCK_SEQPACKET socket (the mock hand's transport and the tests'): a record
// that is not exactly one struct can_frame is never a frame — a short one is reported short, a
// long one long (MSG_TRUNC reports its true size), and the link goes on with the next record.
// The records are written with plain send() of raw bytes, not through the project's encoders.
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "transport/socket_fd.hpp"

using graspd::transport::CanRead;

namespace {

struct SeqpacketPair {
  int fds[2] = {-1, -1};
  SeqpacketPair() { REQUIRE(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) == 0); }
  ~SeqpacketPair() {
    for (int fd : fds)
      if (fd >= 0) close(fd);
  }
  void sendBytes(const std::vector<std::uint8_t>& bytes) const {
    REQUIRE(send(fds[0], bytes.data(), bytes.size(), 0) == static_cast<ssize_t>(bytes.size()));
  }
};

// struct can_frame as linux/can.h lays it out: u32 id, u8 len, 3 padding bytes, 8 data bytes.
std::vector<std::uint8_t> rawFrame(std::uint32_t id, std::uint8_t first_byte) {
  std::vector<std::uint8_t> b(16, 0);
  std::memcpy(b.data(), &id, 4);
  b[4] = 8;
  b[8] = first_byte;
  return b;
}

}  // namespace

TEST_CASE("Short and long SEQPACKET records are reported as such and the frames around them still arrive", "[wire][can]") {
  SeqpacketPair pair;
  pair.sendBytes(rawFrame(0x101, 1));
  pair.sendBytes(std::vector<std::uint8_t>(5, 0xAA));   // short: 5 bytes
  pair.sendBytes(std::vector<std::uint8_t>(40, 0xBB));  // long: 40 bytes, more than a can_frame
  pair.sendBytes(rawFrame(0x102, 2));
  can_frame frame{};
  CHECK(graspd::transport::readCanFrame(pair.fds[1], frame) == CanRead::Frame);
  CHECK(frame.can_id == 0x101u);
  CHECK(frame.data[0] == 1);
  CHECK(graspd::transport::readCanFrame(pair.fds[1], frame) == CanRead::ShortRecord);
  CHECK(graspd::transport::readCanFrame(pair.fds[1], frame) == CanRead::LongRecord);
  CHECK(graspd::transport::readCanFrame(pair.fds[1], frame) == CanRead::Frame);
  CHECK(frame.can_id == 0x102u);  // not the long record's tail
  CHECK(frame.data[0] == 2);
  CHECK(graspd::transport::readCanFrame(pair.fds[1], frame) == CanRead::Nothing);
  close(pair.fds[0]);
  pair.fds[0] = -1;
  CHECK(graspd::transport::readCanFrame(pair.fds[1], frame) == CanRead::Gone);
}
