// Device servers written from docs/protocols.md's byte layouts alone — not from the project's
// encoders, decoders, CRC or socket helpers — for the hostile-device tests: a DLR/HIT II on a
// SOCK_SEQPACKET socket (struct can_frame records), a PA10 control unit and a Tekscan bridge on
// TCP. Each streams a valid device by default and lets a test change what it sends (angles at
// the int16 extremes, an absurd pose, a zero quaternion, out-of-range sensels, short and long
// records, repeated and wrapping sequence numbers). The hand server records every FingerCommand
// it receives, decoded by hand from the document, so a test asserts on what reached the "hand".
//
// Units as the document: angles rad (1e-4 rad per LSB on CAN), m, N·m. Threads: each server runs
// its own; the setters and readers lock a mutex (test code, not real time).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace graspd::testing {

// CRC-32/ISO-HDLC bit by bit (docs/protocols.md §1: reflected 0xEDB88320, init and final ~0).
std::uint32_t documentCrc32(const std::uint8_t* bytes, std::size_t count);

class DocHandServer {
 public:
  static constexpr int kFingers = 5;
  static constexpr int kJoints = 15;
  explicit DocHandServer(std::string path);  // listens on unix:path
  ~DocHandServer();
  std::string endpoint() const { return "unix:" + path_; }

  // What each status cycle reports (rad, rad, N·m; clamped to the int16 range as the wire does).
  void setState(const std::array<double, kJoints>& q, const std::array<double, kJoints>& theta,
                const std::array<double, kJoints>& tau);
  // Raw records to send once, before the next cycle (e.g. 5 or 40 bytes: not a can_frame).
  void sendRawOnce(std::vector<std::uint8_t> record);
  // Every command received, decoded from FingerCommand frames (rad); a row per complete command.
  std::vector<std::array<double, kJoints>> commands() const;
  int statusCycles() const { return cycles_.load(); }

 private:
  void run();
  void serve(int fd);
  std::string path_;
  int listen_fd_ = -1;
  std::atomic<bool> running_{true};
  std::atomic<int> cycles_{0};
  mutable std::mutex mutex_;
  std::array<double, kJoints> q_{}, theta_{}, tau_{};
  std::vector<std::vector<std::uint8_t>> raw_;
  std::array<double, kJoints> partial_{};
  std::vector<std::array<double, kJoints>> commands_;
  std::thread thread_;
};

// A TCP server streaming frames of docs/protocols.md §1 at `rate_hz`; the payload and the
// sequence numbering are the subclass's.
class DocStreamServer {
 public:
  DocStreamServer(const char (&magic)[5], double rate_hz);
  virtual ~DocStreamServer();
  std::string endpoint() const { return "127.0.0.1:" + std::to_string(port_); }
  // The sequence numbers: the first of each new connection (1 as §1 says; a hostile sender may
  // start near 2³² to wrap), and whether each frame repeats its predecessor's.
  void setFirstSequence(std::uint32_t first);
  void setRepeatSequence(bool repeat);
  // The frames graspd sent (commands), by connection: each (type, sequence), read by hand from
  // the §1 header; and closing the connection graspd holds (it must reconnect).
  std::vector<std::vector<std::pair<std::uint8_t, std::uint32_t>>> received() const;
  void dropClient();

 protected:
  // One frame's type and payload, under the mutex.
  virtual void payload(std::uint8_t& type, std::vector<std::uint8_t>& out) = 0;
  void start();
  void stop();
  mutable std::mutex mutex_;

 private:
  void run();
  std::vector<std::uint8_t> frame(std::uint8_t type, const std::vector<std::uint8_t>& payload, std::uint32_t sequence) const;
  char magic_[4];
  double rate_hz_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::uint32_t first_sequence_ = 1, next_sequence_ = 1;
  bool repeat_ = false;
  bool drop_ = false;
  std::vector<std::vector<std::pair<std::uint8_t, std::uint32_t>>> received_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

class DocArmServer : public DocStreamServer {
 public:
  DocArmServer();
  ~DocArmServer() override;
  // The ArmState payload (§3): position m, orientation (w, x, y, z), joints rad, mode, fault code.
  void setState(const std::array<double, 3>& position, const std::array<double, 4>& orientation,
                const std::array<double, 7>& joints, std::uint8_t mode = 2, std::uint8_t fault_code = 0);

 protected:
  void payload(std::uint8_t& type, std::vector<std::uint8_t>& out) override;

 private:
  std::array<double, 3> position_{0.3, 0.0, 0.45};
  std::array<double, 4> orientation_{1.0, 0.0, 0.0, 0.0};
  std::array<double, 7> joints_{};
  std::uint8_t mode_ = 2, fault_code_ = 0;
  std::uint64_t time_ns_ = 0;
};

class DocTactileServer : public DocStreamServer {
 public:
  DocTactileServer();
  ~DocTactileServer() override;
  // The sheet (§2): rows × cols sensels, every one at `value`.
  void setFrame(int rows, int cols, std::uint8_t value);

 protected:
  void payload(std::uint8_t& type, std::vector<std::uint8_t>& out) override;

 private:
  int rows_ = 8, cols_ = 20;
  std::uint8_t value_ = 0;
  std::uint64_t time_ns_ = 0;
};

}  // namespace graspd::testing
