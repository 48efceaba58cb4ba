// GoalIntakeThread: goals turned into sequencer goals on a thread of their own, so that the
// costly part of a goal — parsing its request, building its task wrench set — never holds up the
// supervisor, whose step must stay well under a millisecond whatever it is sent.
//
//   adapter ──submitFromAdapter──▶ [16 requests] ──intake thread: parseGoal──▶ [64 answers] ──▶ supervisor
//
// The intake refuses a goal before parsing it when graspd cannot take one anyway (a goal runs,
// a fault or a held object waits: `refusal` says so), and names an empty id goal-N. Each answer
// is a parsed goal or a refusal with its field; the supervisor submits the goal to the
// sequencer or publishes the refusal. The configuration the goals are checked against is
// replaced by a reload (setConfigFromSupervisor) between goals, never while one is parsed.
//
// Threads: submitFromAdapter from ONE adapter thread, the ...FromSupervisor calls from the ONE
// supervisor thread; the queues are rt::SpscQueue; the intake thread waits on a condition when
// idle (the adapter takes its mutex only to count a request and wake it). start/stop may block.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "config/daemon_config.hpp"
#include "rt/spsc_queue.hpp"
#include "sequencer/grasp_sequencer.hpp"
#include "service/goal_intake.hpp"

namespace graspd::service {

struct IntakeAnswer {
  std::string id;                                // the goal's id (goal-N when it came without)
  std::shared_ptr<sequencer::GraspGoal> goal;    // parsed and within bounds, or null:
  std::string refusal;                           // why not, in words
  std::string field;                             // the field refused ("": graspd's state refused it)
};

class GoalIntakeThread {
 public:
  // `busy` says why graspd takes no goal now ("" when it would): called before any parse.
  // `answered` is called on the intake thread after each answer is queued (the supervisor's
  // wake-up; may be empty).
  GoalIntakeThread(std::shared_ptr<const config::DaemonConfig> config, std::function<std::string()> busy,
                   std::function<void()> answered = {});
  ~GoalIntakeThread();
  GoalIntakeThread(const GoalIntakeThread&) = delete;
  GoalIntakeThread& operator=(const GoalIntakeThread&) = delete;

  void start();
  void stop();

  // False when 16 goals already wait to be parsed: the caller refuses this one at once.
  [[nodiscard]] bool submitFromAdapter(GoalRequest goal);
  bool pollFromSupervisor(std::shared_ptr<const IntakeAnswer>& out) { return answers_.tryPop(out); }
  void setConfigFromSupervisor(std::shared_ptr<const config::DaemonConfig> config);

 private:
  void run();
  IntakeAnswer take(const GoalRequest& request);

  std::function<std::string()> busy_;
  std::function<void()> answered_;
  std::mutex config_mutex_;  // the config pointer only (copied under it, used outside)
  std::shared_ptr<const config::DaemonConfig> config_;
  rt::SpscQueue<std::shared_ptr<const GoalRequest>, 16> requests_;
  rt::SpscQueue<std::shared_ptr<const IntakeAnswer>, 64> answers_;
  std::mutex wake_mutex_;  // guards waiting_ (the adapter holds it only to count and wake)
  std::condition_variable wake_;
  int waiting_ = 0;        // requests queued and not yet taken
  std::atomic<bool> running_{false};
  std::uint64_t unnamed_ = 0;  // intake thread: goal-N for goals without an id
  std::thread thread_;
};

}  // namespace graspd::service
