// graspd: the grasp-control daemon. `graspd --config FILE` runs it (under systemd as a
// Type=notify service, systemd/graspd.service); `graspd --check-config FILE` validates a
// configuration without touching hardware; `--goal FILE` runs one goal (a plan request, as
// `graspctl plan` reads) once graspd is ready, and with `--exit-after-goal` exits with its
// outcome. Exit codes: 0 clean stop (or the goal succeeded), 1 a bad configuration or start-up,
// 2 bad usage, 3 the goal did not succeed.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include "config/daemon_config.hpp"
#include "service/device_set.hpp"
#include "service/goal_intake.hpp"
#include "service/grasp_service.hpp"
#include "service/signal_watcher.hpp"

namespace {

using namespace graspd;

constexpr const char* kUsage =
    "usage: graspd --config FILE [--record-directory DIR] [--goal FILE [--skip-task] [--center-of-mass-uncertainty M]\n"
    "                            [--exit-after-goal]]\n"
    "       graspd --check-config FILE\n"
    "  --config FILE            run with this configuration (YAML, docs/configuration.md)\n"
    "  --check-config FILE      validate the configuration and the drivers' parameters, touch no hardware\n"
    "  --record-directory DIR   write grasp and flight records here (default: the config's record_directory)\n"
    "  --goal FILE              once ready, run this goal (a plan request, docs/graspctl-plan.md)\n"
    "  --skip-task              the goal stops after HOLDING (no task states)\n"
    "  --center-of-mass-uncertainty M\n"
    "                           δc of the held grasp's force problem, m (default: the goal task's)\n"
    "  --exit-after-goal        exit when the goal ends: 0 if it succeeded, 3 otherwise\n"
    "  --log-level LEVEL        debug, info (default), warn, error\n";

struct Options {
  std::string config, check, records, goal, log_level = "info";
  bool skip_task = false, exit_after_goal = false;
  std::optional<double> center_of_mass_uncertainty;  // m
};

std::optional<Options> parseArguments(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      out = argv[++i];
    };
    if (a == "--config") value(o.config);
    else if (a == "--check-config") value(o.check);
    else if (a == "--record-directory") value(o.records);
    else if (a == "--goal") value(o.goal);
    else if (a == "--log-level") value(o.log_level);
    else if (a == "--skip-task") o.skip_task = true;
    else if (a == "--center-of-mass-uncertainty") {
      std::string text;
      value(text);
      char* end = nullptr;
      const double m = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0') throw std::invalid_argument(a + " needs a number (m), got \"" + text + "\"");
      o.center_of_mass_uncertainty = m;
    }
    else if (a == "--exit-after-goal") o.exit_after_goal = true;
    else if (a == "--help" || a == "-h") return std::nullopt;
    else throw std::invalid_argument("unknown option " + a);
  }
  if (o.config.empty() == o.check.empty()) throw std::invalid_argument("give exactly one of --config and --check-config");
  if (o.exit_after_goal && o.goal.empty()) throw std::invalid_argument("--exit-after-goal needs --goal");
  return o;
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
  return 0;
}

// Follows the --goal goal to its end, for --exit-after-goal.
class GoalFollower : public service::GraspListener {
 public:
  void onEvent(const service::ServiceEvent& e) override {
    if (e.kind == service::ServiceEvent::Kind::GoalRejected) finish(false, "rejected: " + e.text);
    if (e.kind == service::ServiceEvent::Kind::Finished)
      finish(e.outcome == sequencer::Outcome::Succeeded, e.text);
    if (e.kind == service::ServiceEvent::Kind::Fault) finish(false, "fault, flight record " + e.text);
    if (e.kind == service::ServiceEvent::Kind::Record) record = e.text;
  }
  void finish(bool ok, const std::string& why) {
    if (done) return;
    done = true;
    succeeded = ok;
    reason = why;
  }
  bool done = false, succeeded = false;
  std::string reason, record;
};

int runDaemon(const Options& o, service::SignalWatcher& signals) {
  auto logger = makeLogger(o.log_level);
  config::DaemonConfig c = config::loadDaemonConfig(o.config);
  if (!o.records.empty()) c.record_directory = o.records;
  service::GraspService daemon(std::move(c), service::ServiceOptions{}, logger);
  GoalFollower follower;
  daemon.setListener(&follower);
  daemon.start();
  if (!o.goal.empty()) {
    service::GoalRequest goal = service::goalFromFile(o.goal);
    goal.skip_task = o.skip_task;
    goal.center_of_mass_uncertainty = o.center_of_mass_uncertainty;
    if (!daemon.submitGoal(goal)) throw std::runtime_error("the goal inbox is full");
  }
  std::thread supervisor([&] { daemon.run(); });
  while (true) {
    const service::SignalEvent s = signals.poll();
    if (s == service::SignalEvent::Terminate || s == service::SignalEvent::Interrupt) break;
    if (s == service::SignalEvent::Hangup) {
      const std::string refused = daemon.requestReload();
      if (refused.empty()) logger->info("SIGHUP: configuration re-read (limits, time-outs, sequence, objects)");
      else logger->warn("SIGHUP: {}", refused);
    }
    if (o.exit_after_goal && follower.done) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  daemon.requestStop();
  supervisor.join();
  if (!o.exit_after_goal) return 0;
  std::cout << "goal " << (follower.succeeded ? "succeeded" : "failed") << ": " << follower.reason << "\n";
  if (!follower.record.empty()) std::cout << "record: " << follower.record << "\n";
  return follower.succeeded ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<Options> options;
  try {
    options = parseArguments(argc, argv);
    if (!options) {
      std::cout << kUsage;
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "graspd: " << e.what() << "\n" << kUsage;
    return 2;
  }
  try {
    if (!options->check.empty()) return checkConfig(options->check);
    service::SignalWatcher signals;  // before any thread: every thread inherits the blocked set
    return runDaemon(*options, signals);
  } catch (const std::exception& e) {
    std::cerr << "graspd: " << e.what() << "\n";
    return 1;
  }
}
