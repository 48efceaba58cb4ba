// The mock's two kinds of server endpoint, with the faults a test can inject into them:
//
//   TcpStreamServer  one client at a time on a TCP port (the PA10 and the Tekscan bridge);
//                    outgoing frames can be silenced, dropped at random, delayed, corrupted (a random byte
//                    flipped per frame with a probability) or truncated (half a frame, then the
//                    connection is closed); the link can be cut and refused for a while.
//   CanHandServer    the hand's side of the CAN link: a SOCK_SEQPACKET Unix socket that accepts
//                    one client ("unix:/path"), or a raw SocketCAN interface ("vcan0") shared
//                    with the driver; status can be silenced.
// Both are non-blocking and serviced from mock_world's one thread.
#pragma once

#include <linux/can.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "transport/socket_fd.hpp"
#include "wire/stream_frame.hpp"

namespace graspd::mocks {

struct StreamFaults {
  bool silent = false;
  double drop_probability = 0.0;  // each outgoing frame lost with this probability
  int delay_ms = 0;
  double corrupt_probability = 0.0;
  bool truncate_next = false;
};

class TcpStreamServer {
 public:
  TcpStreamServer(const std::string& endpoint, std::uint32_t magic, std::size_t max_payload);
  std::string endpoint() const;  // with the real port
  // Accepts a waiting client (unless refused), sends due delayed frames.
  void service(std::int64_t now_ns);
  // Sends (subject to the faults) one frame already encoded with sequence 0: the server numbers it.
  void sendFrame(std::vector<std::uint8_t> frame, std::int64_t now_ns);
  // Reads what the client sent; on_frame for each decoded frame.
  void receive(const std::function<void(const wire::FrameView&)>& on_frame);
  bool connected() const { return client_.valid(); }
  void disconnect(int refuse_ms, std::int64_t now_ns);
  StreamFaults& faults() { return faults_; }
  const wire::DecodeCounters& counters() const { return decoder_.counters(); }
  std::uint64_t clientsAccepted() const { return accepted_; }

 private:
  void transmit(const std::vector<std::uint8_t>& bytes);
  void drop();

  transport::SocketFd listener_;
  transport::SocketFd client_;
  std::string host_;
  wire::FrameDecoder decoder_;
  std::uint32_t sequence_ = 0;
  std::deque<std::pair<std::int64_t, std::vector<std::uint8_t>>> delayed_;
  std::int64_t refuse_until_ns_ = 0;
  StreamFaults faults_;
  std::mt19937 rng_{7};
  std::uint64_t accepted_ = 0;
};

class CanHandServer {
 public:
  explicit CanHandServer(const std::string& endpoint);
  ~CanHandServer();
  const std::string& endpoint() const { return endpoint_; }
  void service();
  void send(const can_frame& frame);
  void receive(const std::function<void(const can_frame&)>& on_frame);
  bool connected() const { return peer_.valid(); }
  // Frames the world could not send because graspd's receive queue was full (world thread only).
  std::uint64_t droppedFrames() const { return dropped_; }
  bool silent = false;

 private:
  std::uint64_t dropped_ = 0;
  std::string endpoint_;
  std::string unix_path_;
  transport::SocketFd listener_;
  transport::SocketFd peer_;
};

}  // namespace graspd::mocks
