// DdsAdapter: graspd's public DDS interface (docs/dds.md) on graspd's internal one. It reads
// graspd/goal and graspd/command and hands them to the GraspService; it writes graspd/plan and
// graspd/forces as the worker answers, keeps the newest graspd/object_pose sample for goals that
// ask for it (object_pose_inbox.hpp), graspd/refusal for every refusal, graspd/result for every
// goal that ended (once its record is written: goal_results.hpp), and graspd/status at
// dds.status_rate_hz from the loop's snapshot buffer and the service's status.
//
// Threads: one publisher thread of its own (start() … stop()) takes the readers, converts and
// submits, and runs every writer — never the control loop, and never the supervisor, whose
// listener calls (onEvent, onPlan, onForces) only queue a copy under a short mutex and wake it.
// The readers' listener (Fast DDS's thread) only wakes it too.
// Goals are checked before anything moves, cheapest first: the bounds of every string and
// sequence (message_bounds.hpp), the conversion (goal_message.hpp) refusing what the IDL cannot
// express, then graspd's intake on its own thread (the planner's request validation, the
// configured limits, a goal while another runs). Every refusal is answered on graspd/refusal
// (reliable, naming the IDL field) and repeated in graspd/status (refused_id, refusal, refusals);
// samples the readers lost or turned away are counted in the status. graspd keeps serving.
// Lifecycle calls may block and throw std::runtime_error (the participant, a topic refused).
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/fwd.h>  // spdlog::logger (declared only)

#include "config/daemon_config.hpp"
#include "dds/dds_participant.hpp"
#include "dds/goal_results.hpp"
#include "dds/object_pose_inbox.hpp"
#include "dds/status_message.hpp"
#include "logging/log_rate_limit.hpp"
#include "graspd.h"
#include "service/grasp_service.hpp"

namespace graspd::dds {

class DdsAdapter : public service::GraspListener {
 public:
  // Creates the participant, its topics, readers and writers (throws); set it as the service's
  // listener before service.start().
  DdsAdapter(service::GraspService& service, const config::DaemonConfig& config, std::shared_ptr<spdlog::logger> logger);
  ~DdsAdapter() override;
  DdsAdapter(const DdsAdapter&) = delete;
  DdsAdapter& operator=(const DdsAdapter&) = delete;

  void start();
  void stop();

  void onEvent(const service::ServiceEvent& event) override;
  void onPlan(const std::string& goal_id, const worker::PlanAnswer& plan) override;
  void onForces(const std::string& goal_id, int task_state, const worker::ForceAnswer& forces) override;

  int domain() const { return participant_.domain(); }

 private:
  struct Outgoing {  // what the supervisor handed over, in order
    std::vector<graspd::GraspPlan> plans;
    std::vector<graspd::GraspForces> forces;
    std::vector<service::ServiceEvent> events;
    std::vector<double> normal_forces;
    bool normal_forces_changed = false;
    bool empty() const { return plans.empty() && forces.empty() && events.empty() && !normal_forces_changed; }
  };
  class ReaderWakeup;  // the goal and command readers' listener
  struct RefusalNote {
    graspd::RefusedMessage message = graspd::REFUSED_GOAL;
    graspd::CommandKind command = graspd::COMMAND_ABORT;
    std::string id, field, reason;
  };
  void run();
  void takeGoals();
  void takeObjectPoses();
  void takeCommands();
  void publishOutgoing();
  void publishStatus();
  void refuse(const RefusalNote& note);

  service::GraspService& service_;
  const config::DaemonConfig& config_;
  std::shared_ptr<spdlog::logger> logger_;
  DdsParticipant participant_;
  std::int64_t status_period_ns_ = 10'000'000;

  std::mutex outgoing_mutex_;  // supervisor → publisher thread; held only to append or swap
  std::condition_variable outgoing_ready_;  // wakes the publisher thread for what was queued
  Outgoing outgoing_;
  std::atomic<bool> incoming_{false};  // a reader has data (set by the readers' listener)
  std::unique_ptr<ReaderWakeup> wakeup_;

  // Publisher thread only.
  control::LoopSnapshot snapshot_{};
  std::vector<double> normal_forces_;
  Refusal refusal_;
  logging::LogRateLimit refusal_log_;  // a burst of refusals is a summary line, not a line each
  std::string record_goal_, record_;
  GoalResults results_;
  graspd::GraspResult result_sample_;
  graspd::GraspGoal goal_sample_;
  graspd::GraspCommand command_sample_;
  graspd::ObjectPoseSample pose_sample_;
  ObjectPoseInbox object_poses_;
  logging::LogRateLimit pose_refusal_log_{1};  // a perception node's stream of bad samples: a line a second
  std::array<std::string, 4> command_ids_;  // per command kind: the goal_id it was sent with

  std::atomic<bool> running_{false};
  std::thread thread_;
};

}  // namespace graspd::dds
