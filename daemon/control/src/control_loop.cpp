// One period of graspd's control loop; see control_loop.hpp.
#include "control/control_loop.hpp"

#include <algorithm>
#include <cmath>

#include "planner_online/invalid_input.hpp"

namespace graspd::control {

namespace {

std::vector<online::FingerKinematics> chains(const online::HandModel& hand) {
  std::vector<online::FingerKinematics> out;
  for (const online::FingerModel& f : hand.fingers) out.emplace_back(f);
  return out;
}

std::vector<Eigen::VectorXd> perFinger(const online::HandModel& hand, const std::vector<double>& v) {
  std::vector<Eigen::VectorXd> out;
  for (int f = 0; f < hand.fingerCount(); ++f)
    out.push_back(Eigen::Map<const Eigen::VectorXd>(v.data() + hand.jointOffset(f), hand.fingers[f].actuated_count));
  return out;
}

CommandLimits completeLimits(CommandLimits limits, const online::HandModel& hand,
                             const std::vector<double>& stiffness, const std::vector<double>& torque_limits) {
  limits.joints = hand.jointCount();
  for (int f = 0; f < hand.fingerCount(); ++f)
    for (int k = 0; k < hand.fingers[f].actuated_count; ++k) {
      const int j = hand.jointOffset(f) + k;
      limits.lower[j] = hand.lower[f][k];
      limits.upper[j] = hand.upper[f][k];
      limits.stiffness[j] = stiffness[j];
      limits.torque_limit[j] = torque_limits[j];
    }
  return limits;
}

SampleBounds completeBounds(SampleBounds bounds, const CommandLimits& limits, int fingers) {
  bounds.joints = limits.joints;
  bounds.lower = limits.lower;
  bounds.upper = limits.upper;
  bounds.fingers = fingers;
  return bounds;
}

FaultDetail linkDetail(drivers::DeviceKind device, drivers::CycleStatus status, std::int64_t receive_ns,
                       std::int64_t now_ns) noexcept {
  FaultDetail d;
  d.has_device = true;
  d.device = device;
  d.field = FaultField::LinkStatus;
  d.status = status;
  d.sample_age_ns = receive_ns == 0 ? -1 : now_ns - receive_ns;
  return d;
}

FaultDetail loopDetail(FaultField field, int index, double value, double bound) noexcept {
  FaultDetail d;
  d.field = field;
  d.index = index;
  d.value = value;
  d.bound = bound;
  return d;
}

bool usable(drivers::CycleStatus s) noexcept { return s == drivers::CycleStatus::Ok; }

Point3 toPoint(const online::Vector3& v) noexcept { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::string_view toString(HandMode mode) noexcept {
  switch (mode) {
    case HandMode::Hold: return "hold";
    case HandMode::MoveTo: return "move_to";
    case HandMode::Close: return "close";
    case HandMode::Force: return "force";
  }
  return "unknown";
}

std::string_view toString(LoopFault fault) noexcept {
  switch (fault) {
    case LoopFault::None: return "none";
    case LoopFault::HandLink: return "hand_link";
    case LoopFault::TactileLink: return "tactile_link";
    case LoopFault::ArmLink: return "arm_link";
    case LoopFault::Overrun: return "overrun";
    case LoopFault::TorqueLimit: return "torque_limit";
    case LoopFault::ContactLost: return "contact_lost";
    case LoopFault::Slip: return "slip";
    case LoopFault::BadSample: return "bad_sample";
    case LoopFault::Tracking: return "tracking";
  }
  return "unknown";
}

ControlLoop::ControlLoop(const online::HandModel& hand, const std::vector<double>& stiffness,
                         const std::vector<double>& torque_limits, const online::FingertipCloud& cloud,
                         ControlLoopSettings settings, LoopDrivers drivers, LoopChannels channels)
    : layout_(hand.jointLayout()),
      settings_(settings),
      drivers_(drivers),
      channels_(channels),
      law_(chains(hand), perFinger(hand, stiffness)),
      contact_stop_({layout_, settings.torque_residual_threshold, settings.stop_kept_deflection}),
      contacts_(hand, cloud, settings.contact),
      limiter_(completeLimits(settings.limits, hand, stiffness, torque_limits)),
      samples_(completeBounds(settings.samples, limiter_.limits(), hand.fingerCount())) {
  using online::InvalidInput;
  if (static_cast<int>(stiffness.size()) != layout_.jointCount())
    throw InvalidInput("stiffness", "expected one per joint (" + std::to_string(layout_.jointCount()) + ")");
  if (static_cast<int>(torque_limits.size()) != layout_.jointCount())
    throw InvalidInput("torque_limits", "expected one per joint");
  if (!(settings.period > 0.0)) throw InvalidInput("period", "expected > 0 s");
  if (settings.write_failure_cycles < 1) throw InvalidInput("write_failure_cycles", "expected ≥ 1");
  if (!(settings.motor_tracking_error > 0.0) || !(settings.link_tracking_error > 0.0) || !(settings.tracking_time > 0.0))
    throw InvalidInput("tracking", "expected errors and a time > 0");
  tracking_cycles_ = std::max(1, static_cast<int>(std::lround(settings.tracking_time / settings.period)));
  if (drivers.hand == nullptr || drivers.tactile == nullptr || drivers.arm == nullptr)
    throw InvalidInput("drivers", "the loop needs a hand, a tactile and an arm driver");
  if (channels.command == nullptr || channels.forces == nullptr || channels.to_supervisor == nullptr ||
      channels.to_worker == nullptr)
    throw InvalidInput("channels", "the command, force and both snapshot buffers are required");
  snapshot_.joint_count = layout_.jointCount();
  snapshot_.finger_count = layout_.fingerCount();
}

void ControlLoop::cycle(std::int64_t now_ns, std::uint64_t missed_before,
                        std::int64_t wake_latency_ns) noexcept {
  ++cycle_;
  snapshot_.missed_deadlines += missed_before;
  // A loop that woke late by L gives the streams L to catch up before a stale link is a fault: what
  // stalled the loop (a shared VM's CPU) may have stalled what feeds the links. The late wake
  // itself is an overrun, counted as such.
  if (missed_before > 0) stale_grace_until_ns_ = std::max(stale_grace_until_ns_, now_ns + std::max<std::int64_t>(0, wake_latency_ns));
  takeCommand();
  readDevices();
  checkFaults(missed_before, now_ns);
  computeCommands(now_ns);
  publish(now_ns, wake_latency_ns);
}

void ControlLoop::takeCommand() noexcept {
  bool fresh = false;
  const LoopCommand& newest = channels_.command->readInPlaceFromRt(&fresh);
  if (!fresh || newest.generation == command_.generation) return;
  const bool force_begins = newest.mode == HandMode::Force && command_.mode != HandMode::Force;
  command_ = newest;
  if (force_begins) force_ramp_cycles_ = 0;
  if (command_.clear_fault) {
    snapshot_.fault = LoopFault::None;
    snapshot_.fault_finger = -1;
    overrun_bucket_ = 0.0;
    torque_streak_ = 0;
  }
  if (command_.mode == HandMode::Close) {
    contact_stop_.reset();
    contacts_.resetDetectors();
  }
  // Each joint's share of the speed: its distance to go over the farthest one's, to the posture
  // where all arrive together (the target, or arrive_together when given). A joint with nothing
  // to go to that posture but some to its target keeps the share of its distance to the target.
  const bool together = command_.has_arrive_together && command_.mode == HandMode::Close;
  const JointArray& meet = together ? command_.arrive_together : command_.target;
  double farthest = 0.0, farthest_target = 0.0;
  for (int j = 0; j < layout_.jointCount(); ++j) {
    farthest = std::max(farthest, std::abs(meet[j] - output_[j]));
    farthest_target = std::max(farthest_target, std::abs(command_.target[j] - output_[j]));
  }
  for (int j = 0; j < layout_.jointCount(); ++j) {
    double share = farthest > 0.0 ? std::abs(meet[j] - output_[j]) / farthest : 0.0;
    if (share == 0.0 && farthest_target > 0.0) share = std::abs(command_.target[j] - output_[j]) / farthest_target;
    rate_share_[j] = command_.synchronized ? share : 1.0;
  }
  holding_started_ = false;
  lost_streak_.fill(0);
}

bool ControlLoop::accepted(const FaultDetail& check) noexcept {
  if (check.field == FaultField::None) return true;
  ++snapshot_.bad_samples;
  latch(LoopFault::BadSample, -1, check);
  return false;
}

void ControlLoop::readDevices() noexcept {
  snapshot_.hand_status = drivers_.hand->read(hand_);
  const std::uint32_t tactile_before = tactile_.sequence;
  const std::int64_t tactile_time_before = tactile_.receive_time_ns;
  snapshot_.tactile_status = drivers_.tactile->read(tactile_);
  snapshot_.arm_status = drivers_.arm->read(arm_read_);
  snapshot_.hand_time_ns = hand_.receive_time_ns;
  snapshot_.tactile_receive_ns = tactile_.receive_time_ns;
  // Nothing is used before its checks: an implausible arm sample leaves the last good one in place.
  if (accepted(samples_.checkArm(arm_read_))) snapshot_.arm = arm_read_;
  // Tactile first: the contact points below are carried by this cycle's centroids.
  const bool new_frame = tactile_.receive_time_ns != tactile_time_before || tactile_.sequence != tactile_before;
  if (usable(snapshot_.tactile_status) && new_frame && accepted(samples_.checkTactile(tactile_))) {
    contacts_.updateTactile(tactile_);
    snapshot_.tactile_time_ns = tactile_.receive_time_ns;
  }
  const int n = layout_.jointCount();
  hand_plausible_ = hand_.receive_time_ns != 0 && accepted(samples_.checkHand(hand_));
  if (!hand_plausible_) return;
  if (!snapshot_.hand_ready) {
    // Hold where the motors are (inside the limits: a plausible motor is at most the tolerance out).
    for (int j = 0; j < n; ++j) output_[j] = limiter_.clampToLimits(j, hand_.motor_position[j]);
    snapshot_.hand_ready = true;
  }
  contacts_.updateKinematics(std::span<const double>(hand_.joint_position.data(), static_cast<std::size_t>(n)));
}

void ControlLoop::latch(LoopFault fault, int finger, const FaultDetail& detail) noexcept {
  if (snapshot_.fault != LoopFault::None) return;  // the first cause is the one reported
  snapshot_.fault = fault;
  snapshot_.fault_finger = finger;
  snapshot_.fault_detail = detail;
  fault_generation_ = command_.generation;
  if (channels_.log != nullptr)
    (void)channels_.log->logFromRt(rt::LogLevel::Error, "control loop fault %.*s (finger %d) at cycle %llu; holding the motor commands",
                                   static_cast<int>(toString(fault).size()), toString(fault).data(), finger,
                                   static_cast<unsigned long long>(cycle_));
}

namespace {

// A device that has not delivered yet is starting, not failing (start-up has its own time-out);
// once it has, stale data is a fault — and a reported device fault always is.
bool linkFailed(drivers::CycleStatus status, bool& seen) noexcept {
  seen = seen || status == drivers::CycleStatus::Ok;
  return status == drivers::CycleStatus::Fault || (seen && status != drivers::CycleStatus::Ok);
}

}  // namespace

void ControlLoop::checkLink(LoopFault fault, drivers::DeviceKind device, drivers::CycleStatus status, bool& seen,
                            std::int64_t receive_ns, std::int64_t now_ns) noexcept {
  if (!linkFailed(status, seen)) return;
  if (status == drivers::CycleStatus::Stale && now_ns < stale_grace_until_ns_) return;  // catching up after a late wake
  latch(fault, -1, linkDetail(device, status, receive_ns, now_ns));
}

void ControlLoop::checkFaults(std::uint64_t missed_before, std::int64_t now_ns) noexcept {
  using drivers::DeviceKind;
  checkLink(LoopFault::HandLink, DeviceKind::Hand, snapshot_.hand_status, seen_hand_, hand_.receive_time_ns, now_ns);
  const bool tactile_needed = command_.mode == HandMode::Close || command_.mode == HandMode::Force;
  if (tactile_needed)
    checkLink(LoopFault::TactileLink, DeviceKind::Tactile, snapshot_.tactile_status, seen_tactile_, tactile_.receive_time_ns, now_ns);
  else
    seen_tactile_ = seen_tactile_ || snapshot_.tactile_status == drivers::CycleStatus::Ok;
  checkLink(LoopFault::ArmLink, DeviceKind::Arm, snapshot_.arm_status, seen_arm_, arm_read_.receive_time_ns, now_ns);
  overrun_bucket_ = std::max(0.0, overrun_bucket_ + static_cast<double>(missed_before) - settings_.overrun_drain);
  if (overrun_bucket_ > settings_.overrun_budget)
    latch(LoopFault::Overrun, -1, loopDetail(FaultField::None, -1, overrun_bucket_, settings_.overrun_budget));
  checkTracking();
  if (command_.mode == HandMode::Force && command_.watch_contacts && holding_started_) checkHeldContacts();
}

void ControlLoop::checkTracking() noexcept {
  if (!hand_plausible_ || !snapshot_.hand_ready || snapshot_.fault != LoopFault::None) return;
  const bool free_motion = command_.mode != HandMode::Force;
  for (int f = 0; f < layout_.fingerCount(); ++f) {
    const bool free_finger = free_motion && !contacts_.contact(f) && !snapshot_.fingers[static_cast<std::size_t>(f)].stopped;
    for (int j = layout_.offset(f); j < layout_.offset(f) + layout_.jointsOf(f); ++j) {
      const auto k = static_cast<std::size_t>(j);
      const double motor_lag = std::abs(output_[k] - hand_.motor_position[k]);
      const double link_lag = std::abs(hand_.motor_position[k] - hand_.joint_position[k]);
      motor_lag_streak_[k] = last_write_ok_ && motor_lag > settings_.motor_tracking_error ? motor_lag_streak_[k] + 1 : 0;
      link_lag_streak_[k] = free_finger && link_lag > settings_.link_tracking_error ? link_lag_streak_[k] + 1 : 0;
      if (motor_lag_streak_[k] >= tracking_cycles_)
        latch(LoopFault::Tracking, f, loopDetail(FaultField::MotorTracking, j, motor_lag, settings_.motor_tracking_error));
      if (link_lag_streak_[k] >= tracking_cycles_)
        latch(LoopFault::Tracking, f, loopDetail(FaultField::LinkTracking, j, link_lag, settings_.link_tracking_error));
    }
  }
}

void ControlLoop::checkHeldContacts() noexcept {
  for (int f = 0; f < layout_.fingerCount(); ++f) {
    const auto k = static_cast<std::size_t>(f);
    // Contact lost: no tactile contact and hardly any of the torque the forces ask for, K(θ − q_ref)
    // (a finger that lost its object closes onto θ, and its spring goes slack).
    double asked = 0.0, measured = 0.0;
    const int offset = layout_.offset(f);
    for (int j = 0; j < layout_.jointsOf(f); ++j) {
      asked = std::max(asked, std::abs(desired_[offset + j] - forces_.link_reference[offset + j]) *
                                  limiter_.limits().stiffness[offset + j]);
      measured = std::max(measured, std::abs(hand_.joint_torque[offset + j]));
    }
    const bool lost = !contacts_.contact(f) && measured < settings_.lost_torque_fraction * asked;
    lost_streak_[k] = lost ? lost_streak_[k] + 1 : 0;
    if (lost_streak_[k] >= settings_.lost_cycles) latch(LoopFault::ContactLost, f);
    if (contacts_.contact(f) && contacts_.centre(f).valid) {
      const online::Vector3 ref(hold_reference_[k][0], hold_reference_[k][1], hold_reference_[k][2]);
      if ((contacts_.pointInTip(f) - ref).norm() > settings_.slip_distance) latch(LoopFault::Slip, f);
    }
  }
}

void ControlLoop::computeCommands(std::int64_t now_ns) noexcept {
  const int n = layout_.jointCount();
  if (!snapshot_.hand_ready) return;
  std::copy_n(output_.begin(), n, desired_.begin());
  const bool faulted = snapshot_.fault != LoopFault::None;
  // In a fault only the reactions run: holding and the slow moves of the safe state.
  const bool move_allowed = !faulted || command_.generation != fault_generation_;
  const HandMode mode = faulted && (command_.mode == HandMode::Close || command_.mode == HandMode::Force)
                            ? HandMode::Hold
                            : command_.mode;
  bool law_clamped = false;
  if (mode == HandMode::MoveTo && move_allowed) {
    moveToward();
  } else if (mode == HandMode::Close) {
    closeFingers(now_ns);
  } else if (mode == HandMode::Force) {
    law_clamped = applyForceLaw(now_ns);
  }
  const std::span<const double> q(hand_.joint_position.data(), static_cast<std::size_t>(n));
  const LimitReport report = limiter_.apply(q, std::span<const double>(output_.data(), static_cast<std::size_t>(n)),
                                            std::span<double>(desired_.data(), static_cast<std::size_t>(n)),
                                            settings_.period);
  if (report.invalid_input)
    latch(LoopFault::BadSample, -1, loopDetail(FaultField::MotorCommand, report.invalid_joint, report.invalid_value, 0.0));
  torque_streak_ = (mode == HandMode::Force && report.torque_clamped) || law_clamped ? torque_streak_ + 1 : 0;
  if (torque_streak_ >= settings_.torque_fault_cycles)
    latch(LoopFault::TorqueLimit, -1, loopDetail(FaultField::Torque, report.worst_joint, 0.0, settings_.limits.torque_margin));
  std::copy_n(desired_.begin(), n, output_.begin());
  writeCommands();
}

void ControlLoop::writeCommands() noexcept {
  last_write_ok_ = false;
  if (!usable(snapshot_.hand_status)) return;  // not while the link is down
  const drivers::CycleStatus s =
      drivers_.hand->write(std::span<const double>(output_.data(), static_cast<std::size_t>(layout_.jointCount())));
  last_write_ok_ = s == drivers::CycleStatus::Ok;
  // Stale: the link is down, which the read side judges with the driver's stale time.
  if (last_write_ok_ || s == drivers::CycleStatus::Stale) {
    write_failure_streak_ = 0;
    return;
  }
  ++snapshot_.hand_write_failures;
  if (++write_failure_streak_ < settings_.write_failure_cycles) return;
  FaultDetail d = loopDetail(FaultField::HandWrite, -1, write_failure_streak_, settings_.write_failure_cycles);
  d.has_device = true;
  d.device = drivers::DeviceKind::Hand;
  d.status = s;
  latch(LoopFault::HandLink, -1, d);
}

void ControlLoop::moveToward() noexcept {
  const double step = std::min(command_.speed, limiter_.limits().motor_speed) * settings_.period;
  for (int j = 0; j < layout_.jointCount(); ++j) {
    const double s = step * rate_share_[j];
    desired_[j] = std::clamp(command_.target[j], output_[j] - s, output_[j] + s);
  }
}

void ControlLoop::closeFingers(std::int64_t now_ns) noexcept {
  const int n = layout_.jointCount();
  moveToward();
  std::array<bool, kMaxFingers> touching{};
  for (int f = 0; f < layout_.fingerCount(); ++f) touching[static_cast<std::size_t>(f)] = contacts_.contact(f);
  (void)contact_stop_.update(cycle_, static_cast<double>(now_ns) * 1e-9,
                             std::span<const bool>(touching.data(), static_cast<std::size_t>(layout_.fingerCount())),
                             {}, std::span<double>(desired_.data(), static_cast<std::size_t>(n)),
                             std::span<const double>(hand_.joint_position.data(), static_cast<std::size_t>(n)));
  for (int f = 0; f < layout_.fingerCount(); ++f) {
    FingerState& s = snapshot_.fingers[static_cast<std::size_t>(f)];
    s.stopped = contact_stop_.stopped(f);
    if (s.stopped && s.stop_cycle == 0) s.stop_cycle = contact_stop_.event(f).cycle;
    bool arrived = !s.stopped;
    for (int j = layout_.offset(f); j < layout_.offset(f) + layout_.jointsOf(f); ++j)
      arrived = arrived && std::abs(desired_[j] - command_.target[j]) < settings_.reach_tolerance;
    s.reached_target = arrived;
  }
}

bool ControlLoop::applyForceLaw(std::int64_t now_ns) noexcept {
  bool fresh = false;
  const ForceSetpoint& newest = channels_.forces->readInPlaceFromRt(&fresh);
  if (fresh && newest.generation != forces_.generation) {
    forces_ = newest;
    snapshot_.contact_to_force_ns = now_ns - forces_.contact_time_ns;
  }
  // Hold until forces of this grasp come (a setpoint of an earlier grasp is never applied).
  if (forces_.generation == 0 || forces_.task_id < command_.min_force_task ||
      forces_.finger_count != layout_.fingerCount())
    return false;
  const int n = layout_.jointCount();
  // All fingers' forces grow in proportion from the moment Force mode begins: the internal
  // forces balance at every scale, so the winding-up does not push the object off its place.
  const double ramp_cycles = settings_.force_ramp_time / settings_.period;
  const double scale = ramp_cycles <= 1.0 ? 1.0 : std::min(1.0, (force_ramp_cycles_ + 1.0) / ramp_cycles);
  ++force_ramp_cycles_;
  for (int f = 0; f < layout_.fingerCount(); ++f) {
    const Point3& p = forces_.force[static_cast<std::size_t>(f)];
    law_forces_[static_cast<std::size_t>(f)] = scale * online::Vector3(p[0], p[1], p[2]);
  }
  const auto& o = snapshot_.arm.pose.orientation;
  const online::Vector3 gravity = online::gravityInHand(Eigen::Quaterniond(o[0], o[1], o[2], o[3]).normalized());
  // At the posture the forces were solved for, not the newest measured one: K(θ − q) is then the
  // asked torque plus K(q_ref − q), a joint stiffness that stops an imbalance of the forces (the
  // model is never exact) from rolling the object and the fingers away together.
  const online::CycleStatus s = law_.compute(std::span<const double>(forces_.link_reference.data(), static_cast<std::size_t>(n)),
                                             std::span<const online::Vector3>(law_forces_.data(), static_cast<std::size_t>(layout_.fingerCount())),
                                             gravity, std::span<double>(desired_.data(), static_cast<std::size_t>(n)));
  if (s != online::CycleStatus::Ok) {
    latch(LoopFault::BadSample, -1, loopDetail(FaultField::ForceLaw, -1, 0.0, 0.0));
    std::copy_n(output_.begin(), n, desired_.begin());
    return false;
  }
  bool beyond = false;
  for (int j = 0; j < n; ++j)
    beyond = beyond || std::abs(desired_[j] - hand_.joint_position[j]) > limiter_.torqueWindow(j) + 1e-9;
  if (!holding_started_) {
    holding_started_ = true;
    for (int f = 0; f < layout_.fingerCount(); ++f)
      hold_reference_[static_cast<std::size_t>(f)] = toPoint(contacts_.pointInTip(f));
  }
  snapshot_.force_generation = forces_.generation;
  return beyond;
}

void ControlLoop::publish(std::int64_t now_ns, std::int64_t wake_latency_ns) noexcept {
  const int n = layout_.jointCount();
  snapshot_.cycle = cycle_;
  snapshot_.time_ns = now_ns;
  snapshot_.command_generation = command_.generation;
  snapshot_.mode = command_.mode;
  std::copy_n(hand_.joint_position.begin(), n, snapshot_.joint_position.begin());
  std::copy_n(hand_.motor_position.begin(), n, snapshot_.motor_position.begin());
  std::copy_n(hand_.joint_torque.begin(), n, snapshot_.joint_torque.begin());
  std::copy_n(output_.begin(), n, snapshot_.motor_command.begin());
  CycleRecord record;
  for (int f = 0; f < layout_.fingerCount(); ++f) {
    FingerState& s = snapshot_.fingers[static_cast<std::size_t>(f)];
    const online::CentreOfForce& c = contacts_.centre(f);
    s.contact = contacts_.contact(f);
    s.load = c.load;
    s.centroid_x = c.x;
    s.centroid_y = c.y;
    s.point_valid = contacts_.pointValid(f);
    s.point = toPoint(contacts_.pointInHand(f));
    s.point_in_tip = toPoint(contacts_.pointInTip(f));
    if (command_.mode != HandMode::Close) s.reached_target = false;
    record.contacts |= s.contact ? 1u << f : 0u;
    record.stopped |= s.stopped ? 1u << f : 0u;
    record.load[static_cast<std::size_t>(f)] = static_cast<float>(c.load);
  }
  channels_.to_supervisor->writeFromRt(snapshot_);
  channels_.to_worker->writeFromRt(snapshot_);
  if (channels_.to_status != nullptr) channels_.to_status->writeFromRt(snapshot_);
  if (channels_.recorder == nullptr) return;
  record.cycle = cycle_;
  record.time_ns = now_ns;
  record.wake_latency_ns = wake_latency_ns;
  record.mode = static_cast<std::uint8_t>(command_.mode);
  record.fault = static_cast<std::uint8_t>(snapshot_.fault);
  record.sequencer_state = command_.sequencer_state;
  record.hand_status = static_cast<std::uint8_t>(snapshot_.hand_status);
  record.tactile_status = static_cast<std::uint8_t>(snapshot_.tactile_status);
  record.arm_status = static_cast<std::uint8_t>(snapshot_.arm_status);
  record.joint_count = static_cast<std::uint8_t>(n);
  record.finger_count = static_cast<std::uint8_t>(layout_.fingerCount());
  for (int j = 0; j < n; ++j) {
    record.joint_position[j] = static_cast<float>(hand_.joint_position[j]);
    record.motor_position[j] = static_cast<float>(hand_.motor_position[j]);
    record.joint_torque[j] = static_cast<float>(hand_.joint_torque[j]);
    record.motor_command[j] = static_cast<float>(output_[j]);
  }
  for (int i = 0; i < 3; ++i) record.wrist_position[i] = static_cast<float>(snapshot_.arm.pose.position[i]);
  channels_.recorder->recordFromRt(record);
}

}  // namespace graspd::control
