// graspd: the grasp-control daemon. `graspd --config FILE` runs it (under systemd as a
// Type=notify service, systemd/graspd.service); `graspd --check-config FILE` validates a
// configuration without touching hardware; `--goal FILE` runs one goal (a plan request, as
// `graspctl plan` reads) once graspd is ready, and with `--exit-after-goal` exits with its
// outcome. Goals, commands and answers travel over DDS (daemon/dds, docs/dds.md) unless
// --no-dds. The command line is CLI11's (`--help`). Exit codes: 0 clean stop (or the goal succeeded), 1 a bad configuration or start-up,
// 2 bad usage, 3 the goal did not succeed.
#include <atomic>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "config/daemon_config.hpp"
#include "dds/dds_adapter.hpp"
#include "dds/fastdds_log.hpp"
#include "service/device_set.hpp"
#include "service/goal_intake.hpp"
#include "service/grasp_service.hpp"
#include "service/ip_address_allow.hpp"
#include "service/signal_watcher.hpp"

namespace {

using namespace graspd;

struct Options {
  std::string config, check, ip_allow, records, state, goal, log_level = "info";
  bool skip_task = false, exit_after_goal = false, no_dds = false;
  std::optional<double> center_of_mass_uncertainty;  // m
  std::optional<int> domain;
};

void defineOptions(CLI::App& app, Options& o) {
  app.description("graspd: the grasp-control daemon (docs/architecture.md). Exit status: 0 a clean stop or a goal "
                  "that succeeded, 1 a bad configuration or start-up, 2 bad usage, 3 the goal did not succeed.");
  auto* config = app.add_option("--config", o.config, "run with this configuration (YAML, docs/configuration.md)");
  auto* check = app.add_option("--check-config", o.check,
                               "validate the configuration and the drivers' parameters, touch no hardware");
  auto* ip_allow = app.add_option("--ip-address-allow", o.ip_allow,
                                  "print the systemd drop-in (IPAddressAllow=) of this configuration's driver endpoints "
                                  "and DDS networks, for graspd.service's IPAddressDeny=any");
  config->excludes(check);
  config->excludes(ip_allow);
  check->excludes(ip_allow);
  app.add_option("--record-directory", o.records, "write grasp and flight records here (default: record_directory)");
  app.add_option("--state-directory", o.state,
                 "keep the grasp state (is an object in the hand?) here across restarts (default: state_directory)");
  auto* goal = app.add_option("--goal", o.goal, "once ready, run this goal (a plan request, docs/graspctl-plan.md)");
  app.add_flag("--skip-task", o.skip_task, "the --goal goal stops after HOLDING (no task states)")->needs(goal);
  app.add_option("--center-of-mass-uncertainty", o.center_of_mass_uncertainty,
                 "δc of the --goal grasp's force problem, m (default: the goal task's)")
      ->check(CLI::Range(0.0, 0.5))
      ->needs(goal);
  app.add_flag("--exit-after-goal", o.exit_after_goal, "exit when the --goal goal ends: 0 if it succeeded, 3 otherwise")
      ->needs(goal);
  app.add_option("--domain", o.domain, "DDS domain id (default: the config's dds.domain)")->check(CLI::Range(0, 232));
  app.add_flag("--no-dds", o.no_dds, "no DDS interface: goals only by --goal");
  app.add_option("--log-level", o.log_level, "debug, info, warn or error")
      ->check(CLI::IsMember({"debug", "info", "warn", "error"}));
}

std::shared_ptr<spdlog::logger> makeLogger(const std::string& level) {
  // Under systemd stdout goes to the journal, which stamps the time itself: no colour, no time.
  const bool journal = std::getenv("JOURNAL_STREAM") != nullptr;
  auto logger = journal ? spdlog::stdout_logger_mt("graspd") : spdlog::stdout_color_mt("graspd");
  logger->set_pattern(journal ? "<%l> %v" : "%Y-%m-%d %H:%M:%S.%e %^%l%$ %v");
  logger->set_level(spdlog::level::from_str(level));
  logger->flush_on(spdlog::level::info);
  return logger;
}

int checkConfig(const std::string& path) {
  const config::DaemonConfig c = config::loadDaemonConfig(path);
  service::DeviceSet devices(c, service::pluginSearchPath(c));
  std::cout << path << ": ok (hand " << c.hand_path << ", " << c.hand.model.jointCount() << " joints; drivers "
            << c.hand_driver.plugin << ", " << c.arm_driver.plugin << ", " << c.tactile_driver.plugin << "; loop "
            << c.loop.rate_hz << " Hz)\n";
  for (const std::string& path : devices.pluginPaths()) std::cout << "  plugin " << path << "\n";
  // A hardware file (world: hardware, the default) holding the simulated world's values: said, not refused.
  for (const std::string& warning : config::simulationValuesIn(c)) std::cout << "  warning: " << warning << "\n";
  return 0;
}

// Follows the --goal goal to its end, for --exit-after-goal, and passes everything on to the DDS
// adapter (the service has one listener).
class GoalFollower : public service::GraspListener {
 public:
  explicit GoalFollower(service::GraspListener* next) : next_(next) {}
  void onEvent(const service::ServiceEvent& e) override {
    if (e.kind == service::ServiceEvent::Kind::GoalRejected) finish(false, "rejected: " + e.text, e.goal_id);
    if (e.kind == service::ServiceEvent::Kind::Finished)
      finish(e.outcome == sequencer::Outcome::Succeeded, e.text, e.goal_id);
    if (e.kind == service::ServiceEvent::Kind::Fault) finish(false, "fault, flight record " + e.text, e.goal_id);
    if (e.kind == service::ServiceEvent::Kind::Record && e.goal_id == goal_id_) {
      std::lock_guard<std::mutex> lock(mutex_);
      record_ = e.text;
    }
    if (next_ != nullptr) next_->onEvent(e);
  }
  void onPlan(const std::string& goal_id, const worker::PlanAnswer& plan) override {
    if (next_ != nullptr) next_->onPlan(goal_id, plan);
  }
  void onForces(const std::string& goal_id, int task_state, const worker::ForceAnswer& forces) override {
    if (next_ != nullptr) next_->onForces(goal_id, task_state, forces);
  }
  void follow(const std::string& goal_id) { goal_id_ = goal_id; }  // before the service runs
  bool done() const { return done_.load(); }
  // After done(): the outcome, in words, and the record.
  bool succeeded() const { return succeeded_; }
  std::string reason() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return reason_;
  }
  std::string record() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return record_;
  }

 private:
  void finish(bool ok, const std::string& why, const std::string& goal_id) {
    if (goal_id_.empty() || goal_id != goal_id_ || done_.load()) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      succeeded_ = ok;
      reason_ = why;
    }
    done_.store(true);
  }
  service::GraspListener* next_;
  std::string goal_id_;
  mutable std::mutex mutex_;
  bool succeeded_ = false;
  std::string reason_, record_;
  std::atomic<bool> done_{false};
};

int runDaemon(const Options& o, service::SignalWatcher& signals) {
  auto logger = makeLogger(o.log_level);
  config::DaemonConfig c = config::loadDaemonConfig(o.config);
  if (!o.records.empty()) c.record_directory = o.records;
  if (!o.state.empty()) c.state_directory = o.state;
  if (o.domain) c.dds.domain = *o.domain;
  // Fast DDS's own messages (a refused certificate, a peer's failed handshake) in graspd's log.
  graspd::dds::FastDdsLog::routeTo([logger](graspd::dds::FastDdsLog::Kind kind, const std::string& category, const std::string& message) {
    if (kind == graspd::dds::FastDdsLog::Kind::Error) logger->error("Fast DDS ({}): {}", category, message);
    else if (kind == graspd::dds::FastDdsLog::Kind::Warning) logger->warn("Fast DDS ({}): {}", category, message);
  });
  service::GraspService daemon(c, service::ServiceOptions{}, logger);
  std::unique_ptr<graspd::dds::DdsAdapter> adapter;
  if (!o.no_dds) adapter = std::make_unique<graspd::dds::DdsAdapter>(daemon, c, logger);
  GoalFollower follower(adapter.get());
  daemon.setListener(&follower);
  daemon.start();
  if (!o.goal.empty()) {
    service::GoalRequest goal = service::goalFromFile(o.goal);
    goal.skip_task = o.skip_task;
    goal.center_of_mass_uncertainty = o.center_of_mass_uncertainty;
    follower.follow(goal.id);
    if (!daemon.submitGoal(goal)) throw std::runtime_error("the goal inbox is full");
  }
  if (adapter) adapter->start();
  std::thread supervisor([&] { daemon.run(); });
  while (true) {
    const service::SignalEvent s = signals.poll();
    if (s == service::SignalEvent::Terminate || s == service::SignalEvent::Interrupt) break;
    if (s == service::SignalEvent::Hangup) {
      // Read and checked here; the supervisor applies it between two steps, in IDLE only.
      const std::string refused = daemon.requestReload();
      if (refused.empty()) logger->info("SIGHUP: configuration re-read; the supervisor applies it in IDLE");
      else logger->warn("SIGHUP: {}", refused);
    }
    if (o.exit_after_goal && follower.done()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  daemon.requestStop();
  supervisor.join();
  if (adapter) adapter->stop();
  if (!o.exit_after_goal) return 0;
  std::cout << "goal " << (follower.succeeded() ? "succeeded" : "failed") << ": " << follower.reason() << "\n";
  if (!follower.record().empty()) std::cout << "record: " << follower.record() << "\n";
  return follower.succeeded() ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("graspd");
  Options options;
  defineOptions(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "graspd: " << e.what() << " (graspd --help lists the options)\n";
    return 2;
  }
  if (options.config.empty() && options.check.empty() && options.ip_allow.empty()) {
    std::cerr << "graspd: give --config FILE or --check-config FILE (graspd --help lists the options)\n";
    return 2;
  }
  try {
    if (!options.check.empty()) return checkConfig(options.check);
    if (!options.ip_allow.empty()) {
      std::cout << service::ipAddressAllowDropIn(config::loadDaemonConfig(options.ip_allow));
      return 0;
    }
    service::SignalWatcher signals;  // before any thread: every thread inherits the blocked set
    return runDaemon(options, signals);
  } catch (const std::exception& e) {
    std::cerr << "graspd: " << e.what() << "\n";
    return 1;
  }
}
