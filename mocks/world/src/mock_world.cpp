// MockWorld: the world's thread, its endpoints and fault injection (see the header).
#include "mocks/mock_world.hpp"
#include "rt/thread_setup.hpp"

#include <linux/can/error.h>
#include <sys/socket.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include "rt/monotonic_clock.hpp"
#include "rt/periodic_loop.hpp"
#include "wire/arm_protocol.hpp"
#include "wire/tactile_protocol.hpp"

namespace graspd::mocks {
namespace {

constexpr std::int64_t kTickNs = 1'000'000;  // the world thread's period: 1 kHz

// Ticks between two sends of a stream at rate_hz (≥ 1).
std::uint64_t ticksPer(double rate_hz) { return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1000.0 / rate_hz))); }

}  // namespace

MockWorld::MockWorld(const WorldConfig& config)
    : config_(config),
      sim_(makeWorldPhysics(config)),
      hand_(config.endpoints.hand),
      arm_(config.endpoints.arm, wire::arm::kMagic, wire::arm::kMaxPayload),
      tactile_(config.endpoints.tactile, wire::tactile::kMagic, wire::tactile::kMaxPayload) {
  id_map_.fingers = sim_->fingerCount();
  arm_endpoint_ = arm_.endpoint();
  tactile_endpoint_ = tactile_.endpoint();
  const auto [host, port] = transport::parseHostPort(config.endpoints.control, true);
  transport::ConnectResult control = transport::listenTcp(host, port);
  if (!control.fd.valid()) throw std::runtime_error(control.error);
  control_listener_ = std::move(control.fd);
  control_endpoint_ = host + ":" + std::to_string(transport::listeningPort(control_listener_));
  motor_command_ = sim_->motorPosition();
  for (const auto& fault : config.faults) {
    const std::string reply = execute(fault, 0);
    if (reply != "ok") throw std::runtime_error("faults: '" + fault + "': " + reply);
  }
  publishSnapshot();
}

MockWorld::~MockWorld() { stop(); }

void MockWorld::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void MockWorld::stop() {
  running_.store(false);
  if (thread_.joinable()) thread_.join();
}

std::string MockWorld::schedulingReport() const {
  std::lock_guard lock(report_mutex_);
  return scheduling_report_;
}

void MockWorld::run() {
  pthread_setname_np(pthread_self(), "mock_world");
  if (config_.priority > 0) {
    rt::RealtimeSettings s;
    s.policy = rt::RealtimePolicy::Warn;  // "when permitted": the world runs either way, and says so
    s.priority = config_.priority;
    s.lock_memory = false;
    s.stack_prefault_bytes = 0;
    s.thread_name = "mock_world";
    const rt::RealtimeReport report = rt::setUpRealtimeThread(s);
    std::lock_guard lock(report_mutex_);
    scheduling_report_ = report.summary();
    for (const std::string& w : report.warnings()) scheduling_report_ += "; " + w;
  } else {
    std::lock_guard lock(report_mutex_);
    scheduling_report_ = "ordinary thread (priority 0)";
  }
  rt::PeriodicLoop loop(kTickNs);
  loop.start();
  while (running_.load()) {
    const rt::CycleTiming timing = loop.waitForNextCycle();
    tick(timing.wake_ns, timing.cycle);
    loop.endCycle();
  }
}

void MockWorld::tick(std::int64_t now_ns, std::uint64_t tick_index) {
  {
    std::vector<std::pair<std::uint64_t, std::string>> requests;
    {
      std::lock_guard lock(mutex_);
      requests.swap(pending_);
    }
    for (auto& [id, command] : requests) {
      std::string reply = execute(command, now_ns);
      std::lock_guard lock(mutex_);
      replies_.emplace_back(id, std::move(reply));
    }
  }
  hand_.service();
  hand_.receive([&](const can_frame& frame) {
    wire::can::FingerCommand command;
    if (wire::can::isHostHeartbeat(id_map_, frame)) return;
    if (!wire::can::decodeCommand(id_map_, frame, command, can_counters_)) return;
    ++hand_commands_;
    for (int j = 0; j < wire::can::kJointsPerFinger; ++j)
      motor_command_[static_cast<std::size_t>(3 * command.finger + j)] = command.theta[static_cast<std::size_t>(j)];
  });
  sim_->setMotorCommand(motor_command_);
  const int substeps = std::max(1, static_cast<int>(std::lround(1e-3 / sim_->stepSize())));
  for (int s = 0; s < substeps; ++s) sim_->step();
  serviceHand(tick_index);
  serviceArm(now_ns, tick_index);
  serviceTactile(now_ns, tick_index);
  serviceControl(now_ns);
  if (tick_index % 10 == 0) publishSnapshot();
}

void MockWorld::serviceHand(std::uint64_t tick_index) {
  if (tick_index % ticksPer(config_.rates.hand_status) == 0) {
    const auto& q = sim_->jointPosition();
    const auto& theta = sim_->motorPosition();
    const std::vector<double> tau = sim_->jointTorque();
    for (int f = 0; f < id_map_.fingers; ++f) {
      const auto at = static_cast<std::size_t>(3 * f);
      can_frame frame{};
      const std::uint8_t status = wire::can::kStatusFingerOk;
      using wire::can::StatusKind;
      if (wire::can::encodeStatus(id_map_, StatusKind::JointPosition, f, std::span<const double, 3>(q.data() + at, 3), status_cycle_, status, frame)) hand_.send(frame);
      if (wire::can::encodeStatus(id_map_, StatusKind::MotorPosition, f, std::span<const double, 3>(theta.data() + at, 3), status_cycle_, status, frame)) hand_.send(frame);
      if (wire::can::encodeStatus(id_map_, StatusKind::JointTorque, f, std::span<const double, 3>(tau.data() + at, 3), status_cycle_, status, frame)) hand_.send(frame);
    }
    ++status_cycle_;
  }
  if (tick_index % 100 == 0) hand_.send(wire::can::encodeHeartbeat(id_map_, {hand_state_, hand_error_, heartbeat_counter_++}));
}

void MockWorld::serviceArm(std::int64_t now_ns, std::uint64_t tick_index) {
  arm_.service(now_ns);
  const bool was_connected = arm_.connected();
  arm_.receive([&](const wire::FrameView& frame) {
    wire::arm::Command command;
    if (!wire::arm::decodeCommand(frame, command, arm_command_errors_)) return;  // counted, ignored
    ++arm_commands_;
    sim_->arm().apply(command);
  });
  // The PA10 side stops the arm when its client goes away (documented in protocols.md).
  if (was_connected && !arm_.connected() && sim_->arm().mode() == wire::arm::ArmMode::Moving) sim_->arm().stopNow();
  if (tick_index % ticksPer(config_.rates.arm_state) == 0)
    arm_.sendFrame(wire::arm::encodeArmState(0, sim_->arm().state(static_cast<std::uint64_t>(now_ns))), now_ns);
}

void MockWorld::serviceTactile(std::int64_t now_ns, std::uint64_t tick_index) {
  tactile_.service(now_ns);
  if (send_bridge_status_) {
    tactile_.sendFrame(wire::tactile::encodeBridgeStatus(0, bridge_status_), now_ns);
    send_bridge_status_ = false;
  }
  if (tick_index % ticksPer(config_.rates.tactile) != 0 || !tactile_.connected()) return;
  const auto& sensels = sim_->renderTactile();
  const auto& settings = sim_->tactileSettings();
  tactile_.sendFrame(wire::tactile::encodeSenselFrame(0, static_cast<std::uint64_t>(now_ns), settings.rows, settings.cols, sensels), now_ns);
}

void MockWorld::serviceControl(std::int64_t now_ns) {
  const int fd = ::accept4(control_listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd >= 0) {
    control_clients_.emplace_back(fd);
    control_buffers_.emplace_back();
  }
  for (std::size_t c = 0; c < control_clients_.size();) {
    char chunk[512];
    const ssize_t n = ::recv(control_clients_[c].get(), chunk, sizeof chunk, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
      control_clients_.erase(control_clients_.begin() + static_cast<std::ptrdiff_t>(c));
      control_buffers_.erase(control_buffers_.begin() + static_cast<std::ptrdiff_t>(c));
      continue;
    }
    if (n > 0) control_buffers_[c].append(chunk, static_cast<std::size_t>(n));
    std::size_t newline;
    while ((newline = control_buffers_[c].find('\n')) != std::string::npos) {
      const std::string line = control_buffers_[c].substr(0, newline);
      control_buffers_[c].erase(0, newline + 1);
      const std::string reply = (line == "state" ? stateJson() : execute(line, now_ns)) + "\n";
      (void)transport::sendAll(control_clients_[c].get(), std::span(reinterpret_cast<const std::uint8_t*>(reply.data()), reply.size()), 100);
    }
    ++c;
  }
}

std::string MockWorld::inject(const std::string& command) {
  if (!running_.load()) return execute(command, rt::monotonicNowNs());
  std::uint64_t id = 0;
  {
    std::lock_guard lock(mutex_);
    id = next_request_++;
    pending_.emplace_back(id, command);
  }
  for (int waited = 0; waited < 2000; ++waited) {
    {
      std::lock_guard lock(mutex_);
      for (auto it = replies_.begin(); it != replies_.end(); ++it)
        if (it->first == id) {
          std::string reply = it->second;
          replies_.erase(it);
          return reply;
        }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return "error: the world's thread did not answer within 2 s";
}

std::string MockWorld::execute(const std::string& line, std::int64_t now_ns) {
  std::istringstream in(line);
  std::string verb;
  in >> verb;
  if (verb == "silence" || verb == "drop" || verb == "delay" || verb == "corrupt" || verb == "disconnect" || verb == "truncate")
    return executeStreamFault(verb, in, now_ns);
  if (verb == "can_error" || verb == "hand_fault" || verb == "arm_fault" || verb == "bridge_status")
    return executeDeviceFault(verb, in);
  if (verb == "freeze" || verb == "load" || verb == "push" || verb == "clear" || verb == "place")
    return executeWorldFault(verb, in);
  return "error: unknown command '" + verb + "'";
}

std::string MockWorld::executeStreamFault(const std::string& verb, std::istream& in, std::int64_t now_ns) {
  std::string target;
  in >> target;
  TcpStreamServer* stream = target == "arm" ? &arm_ : target == "tactile" ? &tactile_ : nullptr;
  if (verb == "silence") {
    std::string state;
    in >> state;
    if (state != "on" && state != "off") return "error: silence TARGET on|off";
    if (target == "hand") hand_.silent = state == "on";
    else if (stream != nullptr) stream->faults().silent = state == "on";
    else return "error: silence: target must be hand, arm or tactile";
    return "ok";
  }
  if (stream == nullptr) return "error: " + verb + ": target must be arm or tactile";
  if (verb == "truncate") {
    stream->faults().truncate_next = true;
    return "ok";
  }
  double value = -1;
  in >> value;
  if (!(value >= 0)) return "error: " + verb + " arm|tactile VALUE (VALUE ≥ 0)";
  if (verb == "delay") stream->faults().delay_ms = static_cast<int>(value);
  else if (verb == "disconnect") stream->disconnect(static_cast<int>(value), now_ns);
  else if (value > 1) return "error: " + verb + ": probability must be in [0, 1]";
  else if (verb == "drop") stream->faults().drop_probability = value;
  else stream->faults().corrupt_probability = value;
  return "ok";
}

std::string MockWorld::executeDeviceFault(const std::string& verb, std::istream& in) {
  if (verb == "can_error") {
    can_frame frame{};
    frame.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
    frame.can_dlc = CAN_ERR_DLC;
    hand_.send(frame);
    return "ok";
  }
  if (verb == "bridge_status") {
    std::string state;
    in >> state;
    if (state == "ok") bridge_status_.state = wire::tactile::BridgeState::Ok;
    else if (state == "sensor_lost") bridge_status_.state = wire::tactile::BridgeState::SensorLost;
    else if (state == "overload") bridge_status_.state = wire::tactile::BridgeState::Overload;
    else return "error: bridge_status ok|sensor_lost|overload";
    send_bridge_status_ = true;
    return "ok";
  }
  int code = -1;
  in >> code;
  if (code < 0 || code > 255) return "error: " + verb + " CODE (0..255)";
  if (verb == "arm_fault") {
    sim_->arm().setFault(static_cast<std::uint8_t>(code));
    return "ok";
  }
  hand_state_ = wire::can::HandState::Fault;
  hand_error_ = static_cast<std::uint8_t>(code);
  hand_.send(wire::can::encodeFault(id_map_, {0xFF, static_cast<std::uint8_t>(code), 0}));
  return "ok";
}

std::string MockWorld::executeWorldFault(const std::string& verb, std::istream& in) {
  if (verb == "freeze") {
    int joint = -1;
    std::string state;
    in >> joint >> state;
    if (joint < 0 || joint >= sim_->jointCount() || (state != "on" && state != "off"))
      return "error: freeze JOINT on|off (JOINT 0.." + std::to_string(sim_->jointCount() - 1) + ")";
    sim_->setFrozen(joint, state == "on");
    return "ok";
  }
  if (verb == "load") {
    int joint = -1;
    double torque = NAN;
    in >> joint >> torque;
    if (joint < 0 || joint >= sim_->jointCount() || !(std::abs(torque) <= 5.0))
      return "error: load JOINT TORQUE (JOINT 0.." + std::to_string(sim_->jointCount() - 1) + ", |TORQUE| ≤ 5 N·m)";
    sim_->setLoad(joint, torque);
    return "ok";
  }
  if (verb == "push") {
    Push p;
    if (!(in >> p.force.x() >> p.force.y() >> p.force.z() >> p.torque.x() >> p.torque.y() >> p.torque.z() >> p.remaining) ||
        !p.force.allFinite() || !p.torque.allFinite() || !(p.remaining > 0))
      return "error: push FX FY FZ TX TY TZ SECONDS (finite, SECONDS > 0)";
    sim_->push(p);
    return "ok";
  }
  if (verb == "place") {
    sim_->placeObject(config_.object_model.pose);
    return "ok";
  }
  hand_.silent = false;  // clear
  arm_.faults() = StreamFaults{};
  tactile_.faults() = StreamFaults{};
  hand_state_ = wire::can::HandState::Operational;
  hand_error_ = 0;
  sim_->arm().clearFault();
  bridge_status_.state = wire::tactile::BridgeState::Ok;
  for (int j = 0; j < sim_->jointCount(); ++j) {
    sim_->setFrozen(j, false);
    sim_->setLoad(j, 0.0);
  }
  return "ok";
}

void MockWorld::publishSnapshot() {
  WorldSnapshot s;
  s.time = sim_->time();
  s.object_pose = sim_->objectPose();
  s.object_velocity = sim_->objectVelocity();
  s.wrist = sim_->arm().pose();
  s.joint_position = sim_->jointPosition();
  s.motor_position = sim_->motorPosition();
  s.joint_torque = sim_->jointTorque();
  s.motor_command = motor_command_;
  s.contacts = sim_->contacts();
  s.hand_parts = sim_->handPartContacts();
  s.hand_commands = hand_commands_;
  s.arm_commands = arm_commands_;
  s.arm_bad_commands = arm_command_errors_.totalErrors() + arm_.counters().totalErrors();
  s.arm_clients = arm_.clientsAccepted();
  s.tactile_clients = tactile_.clientsAccepted();
  s.hand_connected = hand_.connected();
  s.hand_frames_dropped = hand_.droppedFrames();
  s.arm_connected = arm_.connected();
  s.tactile_connected = tactile_.connected();
  std::lock_guard lock(mutex_);
  snapshot_ = std::move(s);
}

WorldSnapshot MockWorld::snapshot() const {
  std::lock_guard lock(mutex_);
  return snapshot_;
}

std::string MockWorld::stateJson() const {
  std::ostringstream out;
  const Vector3 p = sim_->objectPose().translation();
  const Eigen::Isometry3d& wrist = sim_->arm().pose();
  const Eigen::Quaterniond w(wrist.linear());
  out << "{\"engine\":\"" << toString(config_.engine) << "\",\"time\":" << sim_->time() << ",\"object_position\":[" << p.x() << "," << p.y() << "," << p.z()
      << "],\"wrist_position\":[" << wrist.translation().x() << "," << wrist.translation().y() << ","
      << wrist.translation().z() << "],\"wrist_orientation\":[" << w.w() << "," << w.x() << "," << w.y() << ","
      << w.z() << "],\"arm_mode\":\"" << wire::arm::toString(sim_->arm().mode()) << "\",\"arm_commands\":" << arm_commands_
      << ",\"contacts\":[";
  const auto& contacts = sim_->contacts();
  for (std::size_t f = 0; f < contacts.size(); ++f)
    out << (f ? "," : "") << "{\"touching\":" << (contacts[f].touching ? "true" : "false")
        << ",\"normal_force\":" << contacts[f].normal_force << ",\"sliding\":" << (contacts[f].sliding ? "true" : "false")
        << ",\"point_in_object\":[" << contacts[f].anchor_in_object.x() << "," << contacts[f].anchor_in_object.y() << ","
        << contacts[f].anchor_in_object.z() << "]}";
  const HandPartContacts parts = sim_->handPartContacts();
  out << "],\"hand_part_contacts\":{\"with_object\":" << parts.with_object << ",\"with_table\":" << parts.with_table << "}";
  out << ",\"joint_position\":[";
  const auto& q = sim_->jointPosition();
  for (std::size_t i = 0; i < q.size(); ++i) out << (i ? "," : "") << q[i];
  out << "]}";
  return out.str();
}

}  // namespace graspd::mocks
