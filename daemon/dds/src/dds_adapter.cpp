// graspd's DDS adapter; see dds_adapter.hpp.
#include "dds/dds_adapter.hpp"

#include <chrono>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <spdlog/spdlog.h>

#include "dds/goal_message.hpp"
#include "dds/plan_message.hpp"
#include "rt/monotonic_clock.hpp"

namespace graspd::dds {

namespace {

constexpr std::int64_t kIdleNs = 2'000'000;  // the longest the thread sleeps: goals wait ≤ 2 ms

std::string outcomeText(const service::ServiceEvent& e) { return e.text.empty() ? "refused" : e.text; }

}  // namespace

DdsAdapter::DdsAdapter(service::GraspService& service, const config::DaemonConfig& config,
                       std::shared_ptr<spdlog::logger> logger)
    : service_(service),
      config_(config),
      logger_(std::move(logger)),
      participant_(TransportSettings{config.dds.domain, config.dds.interfaces}, "graspd"),
      status_period_ns_(static_cast<std::int64_t>(1e9 / config.dds.status_rate_hz)),
      normal_forces_(static_cast<std::size_t>(config.hand.model.fingerCount()), 0.0) {
  // Every endpoint now, so that clients match before the first goal.
  (void)participant_.reader(Topic::Goal);
  (void)participant_.reader(Topic::Command);
  (void)participant_.writer(Topic::Status);
  (void)participant_.writer(Topic::Plan);
  (void)participant_.writer(Topic::Forces);
}

DdsAdapter::~DdsAdapter() { stop(); }

void DdsAdapter::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
  logger_->info("DDS: domain {}, {}; status at {} Hz", participant_.domain(),
                config_.dds.interfaces.empty() ? "shared memory and loopback only" : "loopback and named interfaces",
                config_.dds.status_rate_hz);
}

void DdsAdapter::stop() {
  if (running_.exchange(false) && thread_.joinable()) thread_.join();
}

void DdsAdapter::onEvent(const service::ServiceEvent& event) {
  using Kind = service::ServiceEvent::Kind;
  if (event.kind != Kind::GoalRejected && event.kind != Kind::CommandRejected && event.kind != Kind::Record) return;
  {
    std::lock_guard<std::mutex> lock(outgoing_mutex_);
    outgoing_.events.push_back(event);
  }
  outgoing_ready_.notify_one();
}

void DdsAdapter::onPlan(const std::string& goal_id, const worker::PlanAnswer& plan) {
  graspd::GraspPlan message = planMessage(goal_id, plan, config_.hand.model);
  {
    std::lock_guard<std::mutex> lock(outgoing_mutex_);
    outgoing_.plans.push_back(std::move(message));
  }
  outgoing_ready_.notify_one();
}

void DdsAdapter::onForces(const std::string& goal_id, int task_state, const worker::ForceAnswer& forces) {
  graspd::GraspForces message = forcesMessage(goal_id, task_state, forces, config_.hand.model);
  std::vector<double> normal = normalForces(forces, config_.hand.model.fingerCount());
  {
    std::lock_guard<std::mutex> lock(outgoing_mutex_);
    outgoing_.forces.push_back(std::move(message));
    if (forces.applied) {
      outgoing_.normal_forces = std::move(normal);
      outgoing_.normal_forces_changed = true;
    }
  }
  outgoing_ready_.notify_one();
}

void DdsAdapter::refuse(const std::string& id, const std::string& reason) {
  refusal_.id = id;
  refusal_.reason = reason;
  ++refusal_.count;
  logger_->warn("DDS: {} refused: {}", id.empty() ? "(no id)" : id, reason);
}

void DdsAdapter::takeGoals() {
  while (takeNext(participant_.reader(Topic::Goal), goal_sample_)) {
    if (goal_sample_.goal_id().empty()) {
      refuse("", "goal_id: expected a non-empty id (every answer carries it)");
      continue;
    }
    try {
      service::GoalRequest request = goalRequest(goal_sample_, config_);
      logger_->debug("DDS goal {}: {}", request.id, request.document);
      if (!service_.submitGoal(std::move(request)))
        refuse(goal_sample_.goal_id(), "graspd's goal inbox is full; send it again");
    } catch (const std::exception& e) {
      refuse(goal_sample_.goal_id(), e.what());
    }
  }
}

void DdsAdapter::takeCommands() {
  while (takeNext(participant_.reader(Topic::Command), command_sample_)) {
    const graspd::GraspCommand& c = command_sample_;
    const service::ServiceStatus status = service_.status();
    const std::string& running = status.goal_id;
    const std::string id = c.goal_id().empty() ? running : c.goal_id();
    service::CommandKind kind{};
    switch (c.kind()) {
      case graspd::COMMAND_ABORT: kind = service::CommandKind::Abort; break;
      case graspd::COMMAND_RELEASE: kind = service::CommandKind::Release; break;
      case graspd::COMMAND_RESET: kind = service::CommandKind::Reset; break;
      default:
        refuse(id, "kind: unknown command " + std::to_string(static_cast<int>(c.kind())) +
                       "; expected COMMAND_ABORT, COMMAND_RELEASE or COMMAND_RESET");
        continue;
    }
    if (kind != service::CommandKind::Reset && status.state == sequencer::GraspState::Idle) {
      refuse(id, "kind: no goal runs (graspd is IDLE)");
      continue;
    }
    if (kind != service::CommandKind::Reset && status.state == sequencer::GraspState::Fault) {
      refuse(id, "kind: graspd is in FAULT (" + status.cause + "); reset it once the cause has cleared");
      continue;
    }
    if (!c.goal_id().empty() && c.goal_id() != running) {
      refuse(c.goal_id(), "goal_id: the command is for goal \"" + c.goal_id() + "\", but graspd's goal is \"" +
                              running + "\"");
      continue;
    }
    if (!service_.command(kind)) refuse(id, "graspd's command inbox is full; send it again");
  }
}

void DdsAdapter::publishOutgoing() {
  Outgoing out;
  {
    std::lock_guard<std::mutex> lock(outgoing_mutex_);
    std::swap(out, outgoing_);
  }
  for (const service::ServiceEvent& e : out.events) {
    if (e.kind == service::ServiceEvent::Kind::Record) {
      record_goal_ = e.goal_id;
      record_ = e.text;
    } else {
      refuse(e.goal_id, outcomeText(e));
    }
  }
  if (out.normal_forces_changed) normal_forces_ = out.normal_forces;
  for (graspd::GraspPlan& p : out.plans) (void)participant_.writer(Topic::Plan).write(&p);
  for (graspd::GraspForces& f : out.forces) (void)participant_.writer(Topic::Forces).write(&f);
}

void DdsAdapter::publishStatus() {
  (void)service_.readLoopSnapshot(snapshot_);
  const service::ServiceStatus status = service_.status();
  if (status.goal_id != record_goal_) record_.clear();
  // Forces belong to the grasp that is held: none outside one.
  const bool holding = status.state != sequencer::GraspState::Idle && status.state != sequencer::GraspState::Fault;
  if (!holding) std::fill(normal_forces_.begin(), normal_forces_.end(), 0.0);
  graspd::GraspStatus m = statusMessage(status, snapshot_, config_.hand.model, normal_forces_, refusal_);
  m.record(status.goal_id == record_goal_ ? record_ : std::string());
  (void)participant_.writer(Topic::Status).write(&m);
}

void DdsAdapter::run() {
  std::int64_t next_status = rt::monotonicNowNs();
  while (running_.load()) {
    takeGoals();
    takeCommands();
    publishOutgoing();
    const std::int64_t now = rt::monotonicNowNs();
    if (now >= next_status) {
      publishStatus();
      next_status += status_period_ns_;
      if (next_status < now) next_status = now + status_period_ns_;  // behind: skip, do not burst
    }
    // Until the next status, what the supervisor queues, or a look at the readers.
    const std::int64_t wait = std::min(next_status - rt::monotonicNowNs(), kIdleNs);
    std::unique_lock<std::mutex> lock(outgoing_mutex_);
    if (wait > 0)
      outgoing_ready_.wait_for(lock, std::chrono::nanoseconds(wait), [this] { return !outgoing_.empty(); });
  }
}

}  // namespace graspd::dds
