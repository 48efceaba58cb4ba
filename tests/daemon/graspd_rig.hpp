// GraspdRig: graspd (GraspService, with the real driver plugins) against an in-process
// MockWorld on private endpoints, its supervisor on a thread, its events collected — the
// integration tests' world. Records go to a scratch directory; systemd is not told anything.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include "config/daemon_config.hpp"
#include "mocks/mock_world.hpp"
#include "scratch_directory.hpp"
#include "service/grasp_service.hpp"
#include "support/config_paths.hpp"
#include "support/mock_world_config.hpp"

namespace graspd::testing {

class EventLog : public service::GraspListener {
 public:
  void onEvent(const service::ServiceEvent& e) override {
    if (keep_.load()) {
      std::lock_guard lock(mutex_);
      events_.push_back({e, std::chrono::steady_clock::now()});
      changed_.notify_all();
    }
    if (next_ != nullptr) next_->onEvent(e);
  }
  void onPlan(const std::string& goal_id, const worker::PlanAnswer& plan) override {
    if (next_ != nullptr) next_->onPlan(goal_id, plan);
  }
  void onForces(const std::string& goal_id, int task_state, const worker::ForceAnswer& forces) override {
    if (next_ != nullptr) next_->onForces(goal_id, task_state, forces);
  }
  void forwardTo(service::GraspListener* next) { next_ = next; }  // before the service starts
  // Whether events are kept (a benchmark sending 100 000 goals stops keeping their refusals,
  // whose ever longer list would cost the supervisor's step its reallocations).
  void keep(bool on) { keep_.store(on); }
  struct Entry {
    service::ServiceEvent event;
    std::chrono::steady_clock::time_point at;
  };
  // Waits for an event matching pred after index `from`; returns its index or -1.
  template <class Pred>
  int waitFor(Pred pred, double seconds, std::size_t from = 0) {
    std::unique_lock lock(mutex_);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (true) {
      for (std::size_t i = from; i < events_.size(); ++i)
        if (pred(events_[i].event)) return static_cast<int>(i);
      if (changed_.wait_until(lock, deadline) == std::cv_status::timeout) return -1;
    }
  }
  std::vector<Entry> snapshot() const {
    std::lock_guard lock(mutex_);
    return events_;
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return events_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Entry> events_;
  std::atomic<bool> keep_{true};
  service::GraspListener* next_ = nullptr;
};

inline void setParameter(config::DriverChoice& driver, const std::string& key, const std::string& value) {
  for (auto& [k, v] : driver.parameters)
    if (k == key) v = value;
}

// The drivers' stale times in the tests. In the sanitized build, with another test beside it, the
// world's arm and tactile streams were seen to stall together for a quarter second (an arm_link
// fault in REACHING that does not happen alone): 500 ms, as the DDS end-to-end tests use.
inline constexpr int kHandStaleMs = 500, kArmStaleMs = 500, kTactileStaleMs = 500;

// An adapter on the service (the DDS adapter), made before the service starts; it gets every
// event, plan and force solution after the rig's EventLog.
using ListenerFactory =
    std::function<service::GraspListener*(service::GraspService&, const config::DaemonConfig&)>;

// The file SIGHUP reloads (GraspService reads config.path again and applies its limits,
// time-outs, sequence, uncertainty and objects): config/sim/graspd.yaml with the rig's time-outs
// and absolute paths, so that a reload keeps the tests' generous time-outs.
inline std::string writeReloadConfig(const ScratchDirectory& dir, const config::DaemonConfig& c) {
  const config::TimeoutConfig& t = c.timeouts;
  std::ifstream in(configPath("sim/graspd.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto line = [&](const std::string& key, const std::string& value) {
    const std::size_t at = text.find("\n" + key + ":");
    if (at == std::string::npos) throw std::runtime_error("config/sim/graspd.yaml no longer has " + key);
    text.replace(at + 1, text.find('\n', at + 1) - at - 1, key + ": " + value);
  };
  line("hand", configPath("hands/dlr_hit2.yaml"));
  line("record_directory", c.record_directory);
  line("state_directory", c.state_directory);
  std::ostringstream timeouts;
  timeouts << "{planning: " << t.planning << ", reaching: " << t.reaching << ", closing: " << t.closing << ", contact: " << t.contact
           << ", force: " << t.force << ", holding: " << t.holding << ", task_state: " << t.task_state << ", release: " << t.release
           << ", shutdown: " << t.shutdown << "}";
  line("timeouts_s", timeouts.str());
  const std::string path = dir.file("graspd.yaml");
  std::ofstream(path) << text;
  return path;
}

// What a test changes of the rig's world and graspd before they start.
struct RigOptions {
  std::optional<Eigen::Isometry3d> world_object;  // {W}: the world's object here, not where its file puts it
  int grasp_attempts = 0;                         // sequence.grasp_attempts; 0: the file's
};

struct GraspdRig {
  ScratchDirectory records{"graspd"};
  ScratchDirectory state{"graspd-state"};  // the state file, apart from the records
  ScratchDirectory reload{"graspd-reload"};  // the configuration file SIGHUP reads again
  mocks::MockWorld world;
  EventLog events;
  config::DaemonConfig config;  // as the service runs it
  std::unique_ptr<service::GraspService> daemon;
  std::thread supervisor;

  // under_systemd: graspd tells systemd its state and pings the watchdog, through sd_notify to
  // whatever $NOTIFY_SOCKET and $WATCHDOG_USEC name (a test's NotifySocket). engine: the world's
  // physics (world_physics.hpp).
  explicit GraspdRig(const ListenerFactory& attach = nullptr, bool under_systemd = false,
                     mocks::PhysicsEngine engine = mocks::PhysicsEngine::Penalty, const RigOptions& options = {})
      : world(worldConfig(engine, options)) {
    world.start();
    config::DaemonConfig& c = config;
    c = config::loadDaemonConfig(configPath("sim/graspd.yaml"));
    setParameter(c.hand_driver, "endpoint", world.handEndpoint());
    setParameter(c.arm_driver, "endpoint", world.armEndpoint());
    setParameter(c.tactile_driver, "endpoint", world.tactileEndpoint());
    // CI runs tests side by side on two cores and mock_world is not real time: stale judgements
    // generous enough that a busy machine is not a device fault (the bounds below use them).
    setParameter(c.hand_driver, "stale_after_ms", std::to_string(kHandStaleMs));
    setParameter(c.arm_driver, "stale_after_ms", std::to_string(kArmStaleMs));
    setParameter(c.tactile_driver, "stale_after_ms", std::to_string(kTactileStaleMs));
    c.record_directory = records.path();
    c.state_directory = state.path();
    // Sanitized builds plan ten times slower, beside other tests: planning may take minutes.
    c.timeouts.planning = 600.0;
    // …and the simulated world runs behind real time there: the arm's motions take longer.
    c.timeouts.reaching = c.timeouts.holding = c.timeouts.release = c.timeouts.task_state = 120.0;
    if (options.grasp_attempts > 0) c.sequence.grasp_attempts = options.grasp_attempts;
    c.path = writeReloadConfig(reload, c);
    auto logger = std::make_shared<spdlog::logger>("graspd-test", std::make_shared<spdlog::sinks::null_sink_mt>());
    service::ServiceOptions service_options;
    service_options.notify_systemd = under_systemd;
    daemon = std::make_unique<service::GraspService>(c, service_options, logger);
    if (attach) events.forwardTo(attach(*daemon, config));
    daemon->setListener(&events);
    daemon->start();
    supervisor = std::thread([this] { daemon->run(); });
  }
  ~GraspdRig() { stop(); }
  static mocks::WorldConfig worldConfig(mocks::PhysicsEngine engine, const RigOptions& options) {
    mocks::WorldConfig w = privateWorldConfig(engine);
    if (options.world_object) w.object_model.pose = *options.world_object;
    return w;
  }
  void stop() {
    if (!supervisor.joinable()) return;
    daemon->requestStop();
    supervisor.join();
    world.stop();
  }
  // Waits until status() satisfies pred.
  template <class Pred>
  bool waitStatus(Pred pred, double seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      if (pred(daemon->status())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return pred(daemon->status());
  }
  // What graspd said (transitions and events) since event `from`, one per line.
  std::string transitionsSince(std::size_t from) {
    std::string out;
    const auto all = events.snapshot();
    for (std::size_t i = from; i < all.size(); ++i)
      if (all[i].event.kind == service::ServiceEvent::Kind::Transition || all[i].event.kind == service::ServiceEvent::Kind::Finished)
        out += all[i].event.text + "\n";
    return out;
  }
  std::vector<std::string> filesStartingWith(const std::string& prefix) const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(records.path()))
      if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path().string());
    return out;
  }
};

}  // namespace graspd::testing
