// GraspService's view of the loop's timing and the devices' health, for the status, the flight
// record's head and the grasp record; see grasp_service.hpp.
#include <cstdio>

#include "control/fault_description.hpp"
#include "rt/monotonic_clock.hpp"
#include "service/grasp_service.hpp"

namespace graspd::service {

namespace {

DeviceState stateOf(const drivers::DriverDiagnostics& d, drivers::CycleStatus status) {
  if (!d.connected) return DeviceState::Disconnected;
  if (status == drivers::CycleStatus::Fault || !d.fault.empty()) return DeviceState::Fault;
  return status == drivers::CycleStatus::Ok ? DeviceState::Ok : DeviceState::Stale;
}

constexpr std::int64_t kHealthPeriodNs = 50'000'000;   // device health refreshed at 20 Hz

}  // namespace

const char* toString(DeviceState state) noexcept {
  switch (state) {
    case DeviceState::Ok: return "ok";
    case DeviceState::Stale: return "stale";
    case DeviceState::Fault: return "fault";
    case DeviceState::Disconnected: return "disconnected";
  }
  return "unknown";
}

void GraspService::markGoalStart() {
  clock_->wakeLatency().mark(goal_wake_mark_);
  clock_->execution().mark(goal_execution_mark_);
  goal_overruns_mark_ = clock_->overruns();
  goal_missed_mark_ = clock_->missedDeadlines();
  goal_cycles_mark_ = clock_->cycles();
}

LoopSpanStats GraspService::goalLoopStats() const {
  LoopSpanStats g;
  g.wake_latency = clock_->wakeLatency().statsSince(goal_wake_mark_);
  g.execution = clock_->execution().statsSince(goal_execution_mark_);
  g.overruns = clock_->overruns() - goal_overruns_mark_;
  g.missed_deadlines = clock_->missedDeadlines() - goal_missed_mark_;
  g.cycles = clock_->cycles() - goal_cycles_mark_;
  return g;
}

// The devices' health, one line each, for the flight record's head.
std::vector<std::string> GraspService::deviceNotes() const {
  std::vector<std::string> notes;
  for (const DeviceHealth& h : devices_health_) {
    std::string note = "device " + h.device + ": " + toString(h.state) + ", last sample " +
                       std::to_string(static_cast<long long>(h.sample_age * 1e3)) + " ms ago, " +
                       std::to_string(h.reconnects) + " reconnects, worst gap " +
                       std::to_string(static_cast<long long>(h.worst_gap * 1e3)) + " ms";
    for (const auto& [kind, count] : h.decode_errors)
      if (count != 0) note += ", " + kind + " " + std::to_string(count);
    if (!h.fault.empty()) note += ", fault: " + h.fault;
    notes.push_back(note);
  }
  return notes;
}

// The grasp record's `loop` (since start), `loop_goal` and `devices` (docs/grasp-records.md).
void GraspService::addLoopAndDevices(config::Json& record) const {
  record["loop"] = config::Json{{"wake_latency", rt::toString(clock_->wakeLatency().stats())},
                                {"execution", rt::toString(clock_->execution().stats())},
                                {"overruns", clock_->overruns()}};
  const LoopSpanStats goal = goalLoopStats();
  record["loop_goal"] = config::Json{{"wake_latency", rt::toString(goal.wake_latency)},
                                     {"execution", rt::toString(goal.execution)},
                                     {"overruns", goal.overruns},
                                     {"missed_deadlines", goal.missed_deadlines},
                                     {"cycles", goal.cycles}};
  config::Json devices = config::Json::array();
  for (const DeviceHealth& h : devices_health_) {
    config::Json errors = config::Json::object();
    for (const auto& [kind, count] : h.decode_errors) errors[kind] = count;
    devices.push_back({{"device", h.device}, {"state", toString(h.state)}, {"sample_age_s", h.sample_age},
                       {"reconnects", h.reconnects}, {"worst_gap_s", h.worst_gap}, {"fault", h.fault},
                       {"decode_errors", errors}});
  }
  record["devices"] = devices;
}

void GraspService::refreshDeviceHealth(std::int64_t now_ns) {
  next_health_ns_ = now_ns + kHealthPeriodNs;
  const std::int64_t read_ns = rt::monotonicNowNs();  // the samples' ages as of now, never negative
  const auto all = devices_->diagnostics();
  const drivers::CycleStatus statuses[3] = {snapshot_.hand_status, snapshot_.arm_status, snapshot_.tactile_status};
  for (std::size_t k = 0; k < all.size() && k < devices_health_.size(); ++k) {
    const drivers::DriverDiagnostics& d = all[k].second;
    DeviceHealth& h = devices_health_[k];
    h.device = all[k].first;
    h.state = stateOf(d, statuses[k]);
    h.sample_age = d.last_sample_ns == 0 ? -1.0 : static_cast<double>(std::max<std::int64_t>(0, read_ns - d.last_sample_ns)) * 1e-9;
    h.reconnects = d.reconnects;
    h.worst_gap = static_cast<double>(d.worst_gap_ns) * 1e-9;
    h.fault = d.fault;
    h.endpoint = d.endpoint;
    h.decode_errors = d.decode_errors;
  }
}

// The loop's fault in words, with the driver's own text for a link fault (its fault code, the
// CAN error class, the bridge's status; for a silent link how long it listened in vain).
std::string GraspService::faultDescription() const {
  std::string text = control::describeFault(snapshot_.fault, snapshot_.fault_detail, joint_names_);
  const control::FaultDetail& d = snapshot_.fault_detail;
  if (!d.has_device || (d.field != control::FaultField::LinkStatus && d.field != control::FaultField::HandWrite)) return text;
  for (const auto& [name, diagnostics] : devices_->diagnostics()) {
    if (name != drivers::toString(d.device)) continue;
    if (!diagnostics.fault.empty()) text += "; the driver says: " + diagnostics.fault;
    if (!diagnostics.connected) text += "; not connected to " + diagnostics.endpoint;
    char silent[96];
    std::snprintf(silent, sizeof silent, "; listened %.1f ms without a sample, %llu reconnects",
                  static_cast<double>(diagnostics.silent_ns) * 1e-6, static_cast<unsigned long long>(diagnostics.reconnects));
    if (d.status == drivers::CycleStatus::Stale) text += silent;
  }
  return text;
}

}  // namespace graspd::service
