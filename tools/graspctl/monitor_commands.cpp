// graspctl watch, status, abort, release, reset; see monitor_commands.hpp.
#include "monitor_commands.hpp"

#include <unistd.h>

#include <chrono>
#include <iostream>

#include "message_text.hpp"

namespace graspd::graspctl {

namespace {

using Clock = std::chrono::steady_clock;

// Finds graspd and its first status; prints why not and returns false.
bool connect(DaemonClient& daemon, const ClientOptions& client, dds::Topic topic, graspd::GraspStatus& first,
             const char* command, std::ostream& err) {
  if (daemon.waitForGraspd(topic, client.connect_timeout) && daemon.nextStatus(first, client.connect_timeout))
    return true;
  err << "graspctl " << command << ": " << (interrupted.load() ? "interrupted" : daemon.noAnswer(client.connect_timeout))
      << "\n";
  return false;
}

const char* commandName(graspd::CommandKind kind) {
  switch (kind) {
    case graspd::COMMAND_ABORT: return "abort";
    case graspd::COMMAND_RELEASE: return "release";
    case graspd::COMMAND_RESET: return "reset";
    case graspd::COMMAND_CONFIRM_EMPTY: return "confirm-empty";
  }
  return "command";
}

}  // namespace

int runWatch(const ClientOptions& client, const WatchOptions& options, std::ostream& out, std::ostream& err) {
  installInterruptHandler();
  DaemonClient daemon(client, ClientUse::Watch);
  graspd::GraspStatus s;
  if (!connect(daemon, client, dds::Topic::Status, s, "watch", err)) return 4;
  const bool overwrite = !client.json && &out == &std::cout && isatty(STDOUT_FILENO) == 1;
  const auto started = Clock::now();
  auto last_live = Clock::now() - std::chrono::hours(1);
  std::string state;
  long task_state = -1;
  auto heard = Clock::now();
  while (!interrupted.load() && (options.duration <= 0.0 || secondsSince(started) < options.duration)) {
    graspd::GraspPlan plan;
    while (daemon.takePlan(plan))
      out << (overwrite ? "\r\033[K" : "") << (client.json ? planJson(plan).dump() :
              "plan for " + plan.goal_id() + ": " + (plan.feasible() ? "feasible" : "NOT feasible: " + plan.failure())) << "\n";
    graspd::GraspForces forces;
    while (daemon.takeForces(forces)) out << (overwrite ? "\r\033[K" : "") << (client.json ? forcesJson(forces).dump() : forcesLine(forces)) << "\n";
    graspd::GraspResult result;
    while (daemon.takeResult(result)) out << (overwrite ? "\r\033[K" : "") << (client.json ? resultJson(result).dump() : resultLine(result)) << "\n";
    if (s.state() != state || s.task_state() != task_state) {
      state = s.state();
      task_state = s.task_state();
      if (!client.json) out << (overwrite ? "\r\033[K" : "") << stateLine(s) << "\n";
    }
    if (secondsSince(last_live) >= options.interval) {
      last_live = Clock::now();
      if (client.json) out << statusJson(s).dump() << "\n";
      else out << (overwrite ? "\r\033[K" : "") << liveLine(s) << (overwrite ? "" : "\n");
      out.flush();
    }
    if (daemon.nextStatus(s, 0.05)) {
      heard = Clock::now();
    } else if (secondsSince(heard) > 3.0) {
      err << (overwrite ? "\n" : "") << "graspctl watch: graspd stopped answering (no status for 3 s)\n";
      return 4;
    }
  }
  if (overwrite) out << "\n";
  return 0;
}

int runStatus(const ClientOptions& client, std::ostream& out, std::ostream& err) {
  DaemonClient daemon(client, ClientUse::Watch);
  graspd::GraspStatus s;
  if (!connect(daemon, client, dds::Topic::Status, s, "status", err)) return 4;
  if (client.json) {
    out << statusJson(s).dump() << "\n";
    return 0;
  }
  out << stateLine(s) << "\n" << liveLine(s) << "\n";
  if (!s.record().empty()) out << "record: " << s.record() << "\n";
  if (s.refusals() > 0) out << "last refusal (" << s.refusals() << " so far): " << s.refused_id() << ": " << s.refusal() << "\n";
  out << "loop: " << s.loop().cycles() << " cycles, " << s.loop().overruns() << " overruns since start; this goal "
      << s.goal_loop().cycles() << " cycles, " << s.goal_loop().overruns() << " overruns, wake p99 "
      << s.goal_loop().wake_latency_p99() * 1e6 << " us\n";
  out << deviceTable(s);
  if (s.object_poses() > 0)
    out << "object pose: newest from \"" << s.object_pose_source() << "\", " << s.object_pose_age() << " s old, "
        << (s.object_pose_refusal().empty() ? "passed its checks" : "refused: " + s.object_pose_refusal()) << " (" << s.object_poses()
        << " samples, " << s.object_poses_refused() << " refused, since graspd started)\n";
  return 0;
}

int runCommand(const ClientOptions& client, const CommandOptions& options, std::ostream& out, std::ostream& err) {
  const char* name = commandName(options.kind);
  DaemonClient daemon(client, ClientUse::Command);
  graspd::GraspStatus s;
  if (!connect(daemon, client, dds::Topic::Command, s, name, err)) return 4;
  const std::uint32_t refusals_before = s.refusals();
  const std::string state_before = s.state();
  graspd::GraspCommand c;
  c.goal_id(options.goal_id);
  c.kind(options.kind);
  if (!daemon.send(c)) {
    err << "graspctl " << name << ": the command could not be written to graspd/command\n";
    return 4;
  }
  const auto sent = Clock::now();
  // An abort while graspd already ends the goal (RELEASE puts the object down, ABORT backs out)
  // is taken and changes nothing: the goal is ending as the abort would end it.
  const bool ending = state_before == "RELEASE" || state_before == "ABORT";
  while (secondsSince(sent) < options.timeout) {
    if (!daemon.nextStatus(s, 0.05)) continue;
    if (s.refusals() > refusals_before) {
      if (client.json) out << config::Json{{"type", "result"}, {"command", name}, {"refused", true}, {"reason", s.refusal()}}.dump() << "\n";
      else err << "graspctl " << name << ": graspd refused it: " << s.refusal() << "\n";
      return 3;
    }
    if (s.state() != state_before) {
      if (client.json) out << config::Json{{"type", "result"}, {"command", name}, {"refused", false}, {"state", s.state()}}.dump() << "\n";
      else out << name << ": graspd is " << stateLine(s) << "\n";
      return 0;
    }
    // Not refused within a status period or two: taken.
    if (options.kind == graspd::COMMAND_ABORT && ending && secondsSince(sent) > 0.5) {
      if (client.json) out << config::Json{{"type", "result"}, {"command", name}, {"refused", false}, {"state", s.state()}}.dump() << "\n";
      else out << name << ": graspd is already ending the goal: " << stateLine(s) << "\n";
      return 0;
    }
  }
  err << "graspctl " << name << ": graspd did not act on it within " << options.timeout << " s (it is "
      << s.state() << ")\n";
  return 4;
}

}  // namespace graspd::graspctl
