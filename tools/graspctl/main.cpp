// graspctl: the command-line client of graspd and the planner's front end. The offline commands
// (analyze, forces, plan, robustness) run the maths here; the client commands (goal, watch,
// status, abort, release, reset, object-pose) talk to a running graspd over DDS (docs/dds.md). The command
// line is CLI11's: `graspctl --help`, `graspctl <command> --help`; bad usage exits 2.
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "analyze_command.hpp"
#include "dds/fastdds_log.hpp"
#include "forces_command.hpp"
#include "goal_command.hpp"
#include "monitor_commands.hpp"
#include "object_pose_command.hpp"
#include "plan_command.hpp"
#include "planner/grasp_robustness.hpp"
#include "robustness_command.hpp"

namespace {

using namespace graspd::graspctl;

// analyze and forces read a stream; plan and robustness take the path itself (a YAML
// request's folder anchors its relative hand path).
int withStream(const std::string& name, const std::string& source, const std::function<int(std::istream&)>& run) {
  if (source == "-") return run(std::cin);
  std::ifstream file(source);
  if (!file) {
    std::cerr << "graspctl " << name << ": " << source << ": cannot open file\n";
    return 1;
  }
  return run(file);
}

struct Offline {
  std::string source;
  AnalyzeOutputOptions analyze;
  bool table = false;
  PlanOutputOptions plan;
  RobustnessOptions robustness;
};

struct Client {
  ClientOptions options;
  std::string goal_file;
  GoalCommandOptions goal;
  WatchOptions watch;
  CommandOptions command;
  std::string pose_file;
  ObjectPoseOptions pose;
};

void addClientOptions(CLI::App* app, Client& c) {
  app->add_option("--domain", c.options.domain, "DDS domain id of graspd (its dds.domain)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app->add_flag("--json", c.options.json, "JSON Lines on stdout, one object per message");
  app->add_option("--connect-timeout", c.options.connect_timeout, "s to wait for graspd to answer")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--security", c.options.security,
                  "DDS Security: this role's folder of scripts/make_dds_pki.sh (an operator's or observer's); docs/dds.md")
      ->envname("GRASPD_DDS_SECURITY")
      ->check(CLI::ExistingDirectory);
}

std::function<int()> defineOffline(CLI::App& app, Offline& o) {
  auto* analyze = app.add_subcommand("analyze", "analyse a grasp (JSON in, JSON out); docs/graspctl-analyze.md");
  analyze->add_flag("--no-wrenches", [&o](std::int64_t) { o.analyze.include_wrenches = false; },
                    "leave out the list of primitive wrenches");
  analyze->add_option("FILE", o.source, "the grasp document, or - for standard input")->required();

  auto* forces = app.add_subcommand("forces", "robust internal forces for a held object; docs/graspctl-forces.md");
  forces->add_flag("--table", o.table, "a per-joint torque summary instead of JSON");
  forces->add_option("FILE", o.source, "the force problem, or - for standard input")->required();

  auto* plan = app.add_subcommand("plan", "plan a robust grasp posture (exit 3: no feasible posture); "
                                          "docs/graspctl-plan.md");
  plan->add_flag("--table", o.plan.table, "a table like the seed's Fig. 7.6 instead of JSON");
  plan->add_option("--svg", o.plan.svg_path, "draw the plan into this SVG file");
  plan->add_option("REQUEST", o.source, "the plan request (YAML or JSON), or - for standard input")->required();

  auto* robust = app.add_subcommand("robustness", "Monte Carlo of a plan over joint errors and friction; "
                                                  "docs/robustness.md");
  robust->add_option("--samples", o.robustness.samples, "Monte Carlo samples (1 … 1000000)")
      ->check(CLI::Range(1, graspd::planner::kMaxRobustnessSamples));
  robust->add_option("--seed", o.robustness.rng_seed, "random seed");
  robust->add_option("--joint-error-deg", o.robustness.joint_error_deg, "joint error, degrees (default: the request's)")
      ->check(CLI::NonNegativeNumber);
  robust->add_option("--friction-reduction", o.robustness.friction_reduction, "k ≥ 1: μ drawn from [μ/k, μ]")
      ->check(CLI::Range(1.0, 100.0));
  robust->add_flag("--table", o.robustness.table, "a table instead of JSON");
  robust->add_option("REQUEST", o.source, "the plan request, or - for standard input")->required();

  return [&o, analyze, forces, plan, robust]() -> int {
    if (analyze->parsed())
      return withStream("analyze", o.source, [&](std::istream& in) { return runAnalyze(in, std::cout, std::cerr, o.analyze); });
    if (forces->parsed())
      return withStream("forces", o.source, [&](std::istream& in) {
        return runForces(in, std::cout, std::cerr, o.table ? ForcesOutput::Table : ForcesOutput::Json);
      });
    if (plan->parsed()) return runPlan(o.source, std::cout, std::cerr, o.plan);
    if (robust->parsed()) return runRobustness(o.source, std::cout, std::cerr, o.robustness);
    return -1;
  };
}

std::function<int()> defineClient(CLI::App& app, Client& c) {
  auto* goal = app.add_subcommand("goal", "send a goal to graspd and follow it to its end (exit 0: it succeeded)");
  goal->add_option("FILE", c.goal_file, "the goal: a plan request, as graspctl plan reads")->required()->check(CLI::ExistingFile);
  goal->add_option("--id", c.goal.id, "the goal's id (default: the file's name and the time)");
  goal->add_flag("--skip-task", c.goal.skip_task, "stop after HOLDING: lift, hold and put back");
  goal->add_option("--hold-time", c.goal.hold_time, "s in HOLDING and each task state")->check(CLI::Range(0.0, 3600.0));
  goal->add_option("--center-of-mass-uncertainty", c.goal.center_of_mass, "m, overrides the task's")
      ->check(CLI::Range(0.0, 0.5));
  const std::map<std::string, graspd::ObjectPoseSource> sources{{"goal", graspd::POSE_FROM_GOAL},
                                                                 {"last-put-down", graspd::POSE_FROM_LAST_PUT_DOWN},
                                                                 {"topic", graspd::POSE_FROM_TOPIC}};
  goal->add_option("--object-pose", c.goal.pose_source,
                   "where the object is: goal (the file's object.pose), last-put-down (where graspd last set "
                   "an object of its shape and size down) or topic (the newest graspd/object_pose sample)")
      ->transform(CLI::CheckedTransformer(sources))
      ->default_str("goal");
  goal->add_option("--plan", c.goal.plan_file, "execute this plan file of graspctl plan (made for the file's object and "
                                                "pose) instead of planning")
      ->check(CLI::ExistingFile);
  goal->add_option("--plan-svg", c.goal.plan_svg, "draw the plan into this SVG file when it arrives");
  goal->add_option("--output", c.goal.output, "keep the run in this folder: the plan, its figure, every message, "
                                              "the plot of the run and the grasp record");
  goal->add_option("--timeout", c.goal.timeout, "s for the whole goal (0: graspd's own time-outs only)")
      ->check(CLI::NonNegativeNumber);
  addClientOptions(goal, c);

  auto* watch = app.add_subcommand("watch", "follow graspd: state changes, plans, forces and a live line");
  watch->add_option("--interval", c.watch.interval, "s between live lines")->check(CLI::PositiveNumber)->capture_default_str();
  watch->add_option("--duration", c.watch.duration, "s to watch (0: until Ctrl-C)")->check(CLI::NonNegativeNumber);
  addClientOptions(watch, c);

  auto* status = app.add_subcommand("status", "graspd's newest status, once");
  addClientOptions(status, c);

  auto* pose = app.add_subcommand("object-pose", "say where the object is on graspd/object_pose, as a perception node would");
  pose->add_option("FILE", c.pose_file, "a goal file: its object's shape, dimensions and pose")->required()->check(CLI::ExistingFile);
  pose->add_option("--position", c.pose.position, "m, the object's position in {W} instead of the file's (X Y Z)");
  pose->add_option("--yaw", c.pose.yaw_deg, "°, turns the file's orientation about the world's z axis")->check(CLI::Range(-180.0, 180.0));
  pose->add_option("--rate", c.pose.rate, "Hz, samples per second")->check(CLI::Range(0.1, 1000.0))->capture_default_str();
  pose->add_option("--duration", c.pose.duration, "s to write (0: until Ctrl-C)")->check(CLI::NonNegativeNumber);
  pose->add_option("--latency", c.pose.latency, "s, the samples' latency field")->check(CLI::Range(0.0, 60.0));
  pose->add_option("--source", c.pose.source, "the samples' source name")->capture_default_str();
  addClientOptions(pose, c);

  std::vector<std::pair<CLI::App*, graspd::CommandKind>> commands;
  const std::pair<const char*, graspd::CommandKind> kinds[] = {
      {"abort", graspd::COMMAND_ABORT}, {"release", graspd::COMMAND_RELEASE}, {"reset", graspd::COMMAND_RESET},
      {"confirm-empty", graspd::COMMAND_CONFIRM_EMPTY}};
  const char* help[] = {"stop the goal that runs: put a held object down, open the hand and back out",
                        "skip the rest of the task (or, in HELD, the held object): put it down where it was taken and back out",
                        "after a fault whose cause has cleared: back to IDLE (HELD if an object stayed in the hand)",
                        "in HELD: the hand is seen empty (the object was taken out by hand); back to IDLE"};
  for (std::size_t i = 0; i < 4; ++i) {
    auto* sub = app.add_subcommand(kinds[i].first, help[i]);
    sub->add_option("--goal", c.command.goal_id, "the goal it is meant for (default: whatever runs)");
    sub->add_option("--timeout", c.command.timeout, "s for graspd to act on it")->check(CLI::PositiveNumber)->capture_default_str();
    addClientOptions(sub, c);
    commands.emplace_back(sub, kinds[i].second);
  }
  return [&c, goal, watch, status, pose, commands]() -> int {
    if (goal->parsed()) return runGoal(c.goal_file, c.options, c.goal, std::cout, std::cerr);
    if (pose->parsed()) return runObjectPose(c.pose_file, c.options, c.pose, std::cout, std::cerr);
    if (watch->parsed()) return runWatch(c.options, c.watch, std::cout, std::cerr);
    if (status->parsed()) return runStatus(c.options, std::cout, std::cerr);
    for (const auto& [sub, kind] : commands)
      if (sub->parsed()) {
        c.command.kind = kind;
        return runCommand(c.options, c.command, std::cout, std::cerr);
      }
    return -1;
  };
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("graspctl: graspd's client and the planner's front end");
  app.require_subcommand(1);
  Offline offline;
  Client client;
  const auto run_offline = defineOffline(app, offline);
  const auto run_client = defineClient(app, client);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "graspctl: " << e.what() << " (graspctl --help, or graspctl COMMAND --help)\n";
    return 2;
  }
  // Fast DDS's own messages (a security plugin's refusal, say) as graspctl's, on stderr.
  graspd::dds::FastDdsLog::routeTo([](graspd::dds::FastDdsLog::Kind kind, const std::string& category, const std::string& message) {
    if (kind == graspd::dds::FastDdsLog::Kind::Info) return;
    std::cerr << "graspctl: Fast DDS " << (kind == graspd::dds::FastDdsLog::Kind::Error ? "error" : "warning") << " ("
              << category << "): " << message << "\n";
  });
  try {
    if (const int status = run_offline(); status >= 0) return status;
    return run_client();
  } catch (const std::exception& e) {  // a participant Fast DDS refused
    std::cerr << "graspctl: " << e.what() << "\n";
    return 1;
  }
}
