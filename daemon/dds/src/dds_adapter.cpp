// graspd's DDS adapter; see dds_adapter.hpp.
#include "dds/dds_adapter.hpp"

#include <chrono>
#include <limits>
#include <tuple>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <spdlog/spdlog.h>

#include "dds/goal_message.hpp"
#include "dds/message_bounds.hpp"
#include "dds/plan_message.hpp"
#include "logging/printable_text.hpp"
#include "planner_online/invalid_input.hpp"
#include "rt/monotonic_clock.hpp"

namespace graspd::dds {

namespace {

constexpr std::int64_t kIdleNs = 2'000'000;  // the longest the thread sleeps without a wake-up
constexpr int kSamplesPerPass = 64;          // goals or commands taken per pass (then commands and writers)

std::string outcomeText(const service::ServiceEvent& e) { return e.text.empty() ? "refused" : e.text; }

// The refusal of a request document's field, under the goal's IDL name for it.
std::pair<std::string, std::string> idlRefusal(const online::InvalidInput& e) {
  return {idlField(e.field()), idlMessage(e.field(), e.what())};
}

graspd::CommandKind idlCommand(service::CommandKind k) {
  switch (k) {
    case service::CommandKind::Abort: return graspd::COMMAND_ABORT;
    case service::CommandKind::Release: return graspd::COMMAND_RELEASE;
    case service::CommandKind::Reset: return graspd::COMMAND_RESET;
    case service::CommandKind::ConfirmEmpty: return graspd::COMMAND_CONFIRM_EMPTY;
  }
  return graspd::COMMAND_ABORT;
}

}  // namespace

// Fast DDS's thread: only a flag and a wake-up, so the publisher thread takes new samples at once.
class DdsAdapter::ReaderWakeup : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit ReaderWakeup(DdsAdapter& adapter) : adapter_(adapter) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    (void)reader;
    adapter_.incoming_.store(true);
    adapter_.outgoing_ready_.notify_one();
  }

 private:
  DdsAdapter& adapter_;
};

DdsAdapter::DdsAdapter(service::GraspService& service, const config::DaemonConfig& config,
                       std::shared_ptr<spdlog::logger> logger)
    : service_(service),
      config_(config),
      logger_(std::move(logger)),
      participant_(TransportSettings{config.dds.domain, config.dds.interfaces, config.dds.security}, "graspd"),
      status_period_ns_(static_cast<std::int64_t>(1e9 / config.dds.status_rate_hz)),
      normal_forces_(static_cast<std::size_t>(config.hand.model.fingerCount()), 0.0),
      object_poses_(config.dds.object_pose_max_age) {
  // Every endpoint now, so that clients match before the first goal.
  wakeup_ = std::make_unique<ReaderWakeup>(*this);
  (void)participant_.reader(Topic::Goal).set_listener(wakeup_.get(), eprosima::fastdds::dds::StatusMask::data_available());
  (void)participant_.reader(Topic::Command).set_listener(wakeup_.get(), eprosima::fastdds::dds::StatusMask::data_available());
  // No wake-up for poses: a goal that asks for one takes what the pass before it read.
  (void)participant_.reader(Topic::ObjectPose);
  (void)participant_.writer(Topic::Status);
  (void)participant_.writer(Topic::Plan);
  (void)participant_.writer(Topic::Forces);
  (void)participant_.writer(Topic::Refusal);
  (void)participant_.writer(Topic::Result);
}

DdsAdapter::~DdsAdapter() {
  stop();
  (void)participant_.reader(Topic::Goal).set_listener(nullptr);
  (void)participant_.reader(Topic::Command).set_listener(nullptr);
}

void DdsAdapter::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
  logger_->info("DDS: domain {}, {}; status at {} Hz; {}", participant_.domain(),
                config_.dds.interfaces.empty() ? "shared memory and loopback only" : "loopback and named interfaces",
                config_.dds.status_rate_hz,
                participant_.secured() ? "DDS Security on (certificate " + config_.dds.security.certificate + ")"
                                       : std::string("DDS Security off: any local process may send goals"));
  if (!participant_.secured() && !config_.dds.interfaces.empty())
    logger_->warn("DDS: dds.allow_insecure_network: anyone on {} may send goals and resets", config_.dds.interfaces.front());
}

void DdsAdapter::stop() {
  if (!running_.exchange(false) || !thread_.joinable()) return;
  thread_.join();
  // What the supervisor queued as it stopped (a goal cut short by shutdown ends too), and every
  // result still waiting: graspd will not write their records any more.
  publishOutgoing();
  while (results_.takeReady(std::numeric_limits<std::int64_t>::max(), result_sample_))
    (void)participant_.writer(Topic::Result).write(&result_sample_);
}

void DdsAdapter::onEvent(const service::ServiceEvent& event) {
  using Kind = service::ServiceEvent::Kind;
  if (event.kind != Kind::GoalRejected && event.kind != Kind::CommandRejected && event.kind != Kind::Record &&
      event.kind != Kind::Ended && event.kind != Kind::Fault)
    return;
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

void DdsAdapter::refuse(const RefusalNote& note) {
  refusal_.id = note.id.size() <= MessageBounds::kIdBytes ? note.id : logging::printable(note.id);
  refusal_.reason = boundedFailure(note.reason);
  ++refusal_.count;
  graspd::GraspRefusal m;
  m.goal_id(refusal_.id);
  m.message(note.message);
  m.command(note.command);
  m.field(note.field);
  m.reason(refusal_.reason);
  m.refusals(refusal_.count);
  (void)participant_.writer(Topic::Refusal).write(&m);
  std::uint64_t held_back = 0;
  const bool log = refusal_log_.allow(rt::monotonicNowNs(), held_back);
  if (held_back > 0) logger_->warn("DDS: … and {} more refusals in the second before (lines held back)", held_back);
  if (!log) return;
  logger_->warn("DDS: {} {} refused: {}", note.message == graspd::REFUSED_GOAL ? "goal" : "command",
                note.id.empty() ? "(no id)" : logging::printable(note.id), logging::printable(note.reason, 1024));
}

void DdsAdapter::takeGoals() {
  for (int k = 0; k < kSamplesPerPass && takeNext(participant_.reader(Topic::Goal), goal_sample_); ++k) {
    RefusalNote note{graspd::REFUSED_GOAL, graspd::COMMAND_ABORT, goal_sample_.goal_id(), {}, {}};
    try {
      checkGoalBounds(goal_sample_, config_.limits);  // first: a few comparisons, whatever was sent
      service::GoalRequest request = goalRequest(goal_sample_, config_);
      if (request.pose_source == sequencer::ObjectPoseSource::Topic) request.observed = object_poses_.observed(rt::monotonicNowNs());
      if (service_.submitGoal(std::move(request))) continue;
      note.reason = "graspd's goal intake is full (16 goals wait to be checked); send it again";
    } catch (const online::InvalidInput& e) {
      std::tie(note.field, note.reason) = idlRefusal(e);
    } catch (const std::exception& e) {
      note.reason = e.what();
    }
    refuse(note);
  }
}

void DdsAdapter::takeObjectPoses() {
  for (int k = 0; k < kSamplesPerPass && takeNext(participant_.reader(Topic::ObjectPose), pose_sample_); ++k) {
    const std::string refusal = object_poses_.offer(pose_sample_, rt::monotonicNowNs());
    if (refusal.empty()) continue;
    std::uint64_t held_back = 0;
    const bool log = pose_refusal_log_.allow(rt::monotonicNowNs(), held_back);
    if (held_back > 0) logger_->warn("DDS: … and {} more graspd/object_pose samples refused in the second before", held_back);
    if (log)
      logger_->warn("DDS: graspd/object_pose sample from \"{}\" refused ({} of {} since start): {}",
                    logging::printable(pose_sample_.source(), ObjectPoseInbox::kSourceBytes), object_poses_.refused(),
                    object_poses_.received(), logging::printable(refusal, 1024));
  }
}

void DdsAdapter::takeCommands() {
  for (int k = 0; k < kSamplesPerPass && takeNext(participant_.reader(Topic::Command), command_sample_); ++k) {
    const graspd::GraspCommand& c = command_sample_;
    RefusalNote note{graspd::REFUSED_COMMAND, c.kind(), c.goal_id(), {}, {}};
    try {
      checkCommandBounds(c);
    } catch (const online::InvalidInput& e) {
      note.field = e.field();
      note.reason = e.what();
      refuse(note);
      continue;
    }
    service::CommandKind kind{};
    switch (c.kind()) {
      case graspd::COMMAND_ABORT: kind = service::CommandKind::Abort; break;
      case graspd::COMMAND_RELEASE: kind = service::CommandKind::Release; break;
      case graspd::COMMAND_RESET: kind = service::CommandKind::Reset; break;
      case graspd::COMMAND_CONFIRM_EMPTY: kind = service::CommandKind::ConfirmEmpty; break;
      default:
        note.field = "kind";
        note.reason = "kind: unknown command " + std::to_string(static_cast<int>(c.kind())) +
                      "; expected COMMAND_ABORT, COMMAND_RELEASE, COMMAND_RESET or COMMAND_CONFIRM_EMPTY";
        refuse(note);
        continue;
    }
    const std::string running = service_.status().goal_id;
    if (!c.goal_id().empty() && c.goal_id() != running) {
      note.field = "goal_id";
      note.reason = "goal_id: the command is for goal \"" + logging::printable(c.goal_id()) + "\", but graspd's goal is \"" +
                    logging::printable(running) + "\"";
      refuse(note);
      continue;
    }
    // The sequencer says whether the command fits graspd's state; a refusal comes back as an event.
    command_ids_[static_cast<std::size_t>(kind)] = c.goal_id();
    if (service_.command(kind)) continue;
    note.reason = "graspd's command inbox is full; send it again";
    refuse(note);
  }
}

void DdsAdapter::publishOutgoing() {
  Outgoing out;
  {
    std::lock_guard<std::mutex> lock(outgoing_mutex_);
    std::swap(out, outgoing_);
  }
  using Kind = service::ServiceEvent::Kind;
  for (const service::ServiceEvent& e : out.events) {
    if (e.kind == Kind::Ended) {
      results_.ended(e, rt::monotonicNowNs());
    } else if (e.kind == Kind::Fault) {
      results_.written(e);
    } else if (e.kind == Kind::Record) {
      record_goal_ = e.goal_id;
      record_ = e.text;
      results_.written(e);
    } else if (e.kind == Kind::CommandRejected) {
      refuse({graspd::REFUSED_COMMAND, idlCommand(e.command), command_ids_[static_cast<std::size_t>(e.command)], e.field,
              outcomeText(e)});
    } else {
      // The intake names the request document's field; the sender wrote the goal's.
      refuse({graspd::REFUSED_GOAL, graspd::COMMAND_ABORT, e.goal_id, idlField(e.field), idlMessage(e.field, outcomeText(e))});
    }
  }
  if (out.normal_forces_changed) normal_forces_ = out.normal_forces;
  for (graspd::GraspPlan& p : out.plans) (void)participant_.writer(Topic::Plan).write(&p);
  for (graspd::GraspForces& f : out.forces) (void)participant_.writer(Topic::Forces).write(&f);
  while (results_.takeReady(rt::monotonicNowNs(), result_sample_))
    (void)participant_.writer(Topic::Result).write(&result_sample_);
}

void DdsAdapter::publishStatus() {
  (void)service_.readLoopSnapshot(snapshot_);
  const service::ServiceStatus status = service_.status();
  if (status.goal_id != record_goal_) record_.clear();
  // Forces belong to the grasp that is held: none outside one.
  const bool holding = status.state != sequencer::GraspState::Idle && status.state != sequencer::GraspState::Fault &&
                       status.state != sequencer::GraspState::Held;
  if (!holding) std::fill(normal_forces_.begin(), normal_forces_.end(), 0.0);
  graspd::GraspStatus m = statusMessage(status, snapshot_, config_.hand.model, normal_forces_, refusal_);
  m.record(status.goal_id == record_goal_ ? record_ : std::string());
  m.goals_lost(participant_.samplesLost(Topic::Goal));
  m.goals_deferred(participant_.samplesRejected(Topic::Goal));
  m.commands_lost(participant_.samplesLost(Topic::Command));
  m.object_poses(object_poses_.received());
  m.object_poses_refused(object_poses_.refused());
  m.object_pose_source(object_poses_.newestSource());
  m.object_pose_age(object_poses_.newestAge(rt::monotonicNowNs()));
  m.object_pose_refusal(boundedFailure(object_poses_.newestRefusal()));
  (void)participant_.writer(Topic::Status).write(&m);
}

void DdsAdapter::run() {
  std::int64_t next_status = rt::monotonicNowNs();
  while (running_.load()) {
    incoming_.store(false);  // before the takes: a sample arriving during them wakes the next wait
    takeCommands();  // first: an abort never waits behind a burst of goals
    takeObjectPoses();  // before the goals: a goal sent just after a pose finds it
    takeGoals();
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
      outgoing_ready_.wait_for(lock, std::chrono::nanoseconds(wait),
                               [this] { return !outgoing_.empty() || incoming_.load(); });
  }
}

}  // namespace graspd::dds
