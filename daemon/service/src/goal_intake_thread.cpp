// graspd's goal intake thread; see goal_intake_thread.hpp.
#include "service/goal_intake_thread.hpp"

#include <pthread.h>

#include <chrono>

#include "planner_online/invalid_input.hpp"

namespace graspd::service {

GoalIntakeThread::GoalIntakeThread(std::shared_ptr<const config::DaemonConfig> config, std::function<std::string()> busy,
                                   std::function<void()> answered)
    : busy_(std::move(busy)), answered_(std::move(answered)), config_(std::move(config)) {}

GoalIntakeThread::~GoalIntakeThread() { stop(); }

void GoalIntakeThread::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] {
    pthread_setname_np(pthread_self(), "graspd_intake");
    run();
  });
}

void GoalIntakeThread::stop() {
  {
    std::lock_guard lock(wake_mutex_);
    if (!running_.exchange(false)) return;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool GoalIntakeThread::submitFromAdapter(GoalRequest goal) {
  if (!requests_.tryPush(std::make_shared<const GoalRequest>(std::move(goal)))) return false;
  {
    std::lock_guard lock(wake_mutex_);  // so that the intake thread cannot miss the wake-up
    ++waiting_;
  }
  wake_.notify_one();
  return true;
}

void GoalIntakeThread::setConfigFromSupervisor(std::shared_ptr<const config::DaemonConfig> config) {
  std::lock_guard lock(config_mutex_);
  config_ = std::move(config);
}

IntakeAnswer GoalIntakeThread::take(const GoalRequest& request) {
  IntakeAnswer a;
  a.id = request.id.empty() ? "goal-" + std::to_string(++unnamed_) : request.id;
  a.refusal = busy_();
  if (!a.refusal.empty()) return a;
  std::shared_ptr<const config::DaemonConfig> config;
  {
    std::lock_guard lock(config_mutex_);
    config = config_;
  }
  try {
    GoalRequest named = request;
    named.id = a.id;
    a.goal = std::make_shared<sequencer::GraspGoal>(parseGoal(named, *config));
  } catch (const online::InvalidInput& e) {
    a.field = e.field();
    a.refusal = e.what();
  } catch (const std::exception& e) {
    a.refusal = e.what();
  }
  return a;
}

void GoalIntakeThread::run() {
  while (running_.load()) {
    std::shared_ptr<const GoalRequest> request;
    if (!requests_.tryPop(request)) {
      std::unique_lock lock(wake_mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return waiting_ > 0 || !running_.load(); });
      continue;
    }
    {
      std::lock_guard lock(wake_mutex_);
      --waiting_;
    }
    auto answer = std::make_shared<const IntakeAnswer>(take(*request));
    // The supervisor takes answers when woken and every step (5 ms); wait for room rather than lose one.
    while (running_.load() && !answers_.tryPush(answer)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (answered_) answered_();
  }
}

}  // namespace graspd::service
