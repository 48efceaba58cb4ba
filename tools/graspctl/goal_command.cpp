// `graspctl goal`; see goal_command.hpp.
#include "goal_command.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <vector>

#include "config/document_file.hpp"
#include "config/plan_file.hpp"
#include "config/plan_request.hpp"
#include "dds/goal_message.hpp"
#include "dds/plan_message.hpp"
#include "message_text.hpp"
#include "plan_command.hpp"
#include "plan_svg.hpp"
#include "run_plot.hpp"

namespace graspd::graspctl {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kForcesEvery = 5.0;  // s between force lines that say nothing new

std::string defaultId(const std::string& path) {
  return std::filesystem::path(path).stem().string() + "-" + std::to_string(std::time(nullptr));
}

std::string millimetres(const graspd::Vector3& p) {
  char s[64];
  std::snprintf(s, sizeof s, "(%.1f, %.1f, %.1f) mm", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
  return s;
}

struct GoalFromFile {
  config::PlanRequest request;
  graspd::GraspGoal goal;
};

// What a goal's run looks like from the status stream.
class GoalFollower {
 public:
  GoalFollower(std::string id, const config::PlanRequest& request, const ClientOptions& client,
               const GoalCommandOptions& options, std::ostream& out)
      : id_(std::move(id)), request_(request), client_(client), options_(options), out_(out) {
    if (options_.output) {
      std::filesystem::create_directories(*options_.output);
      run_.open(outputFile("run.jsonl"));
      if (!run_) throw std::runtime_error("cannot write " + outputFile("run.jsonl"));
    }
  }

  void plan(const graspd::GraspPlan& p) {
    if (p.goal_id() != id_) return;
    if (options_.output) keepPlan(p);
    if (client_.json) {
      out_ << planJson(p).dump() << "\n";
    } else {
      out_ << "plan:\n";
      if (auto shown = dds::plannedGraspForDisplay(p, request_.hand.model, request_.object.pose))
        writePlanTable(request_, *shown, out_);
      else
        out_ << "  " << p.failure() << "\n";
    }
    if (options_.plan_svg && p.joint_angles().size() == static_cast<std::size_t>(request_.hand.model.jointCount())) {
      std::ofstream svg(*options_.plan_svg);
      writePlanSvg(request_, *dds::plannedGraspForDisplay(p, request_.hand.model, request_.object.pose), svg);
      if (!client_.json) out_ << "plan drawn: " << *options_.plan_svg << "\n";
    }
    out_.flush();
  }

  // JSON: every solution. Text: the first of each task state, each change between applied and
  // not, and otherwise one every few seconds (the worker re-solves as the contacts move).
  void forces(const graspd::GraspForces& f) {
    if (f.goal_id() != id_) return;
    if (run_.is_open()) run_ << forcesJson(f).dump() << "\n";
    if (client_.json) {
      out_ << forcesJson(f).dump() << "\n" << std::flush;
      return;
    }
    const bool news = f.task_state() != forces_state_ || f.feasible() != forces_feasible_;
    if (!news && secondsSince(forces_printed_) < kForcesEvery) return;
    forces_state_ = f.task_state();
    forces_feasible_ = f.feasible();
    forces_printed_ = Clock::now();
    out_ << "  " << forcesLine(f) << "\n" << std::flush;
  }

  // graspd/refusal named this goal: the end, with graspd's reason.
  int refused(const std::string& reason, std::ostream& err) {
    refused_ = true;
    reason_ = reason;
    return result(err);
  }
  // graspd/result named this goal: how it ended, and its records.
  void ended(const graspd::GraspResult& r) {
    if (r.state() != state_ && !client_.json) {  // the status with the end may not have come
      std::string line = r.state() + " " + id_ + ": " + r.outcome();
      if (!r.cause().empty()) line += " (" + r.cause() + ")";
      out_ << line << "\n";
    }
    state_ = r.state();
    outcome_ = r.outcome();
    reason_ = r.cause();
    record_ = r.record();
    flight_record_ = r.flight_record();
  }
  // True once graspd refused the goal (then result() says so); statuses are shown and plotted.
  bool status(const graspd::GraspStatus& s, std::uint32_t refusals_before) {
    if (s.refusals() > refusals_before && s.refused_id() == id_) {
      refused_ = true;
      reason_ = s.refusal();
      return true;
    }
    if (s.goal_id() != id_) return false;
    if (run_.is_open()) {
      run_ << statusJson(s).dump() << "\n";
      plot_.add(s);
    }
    if (s.state() != state_ || s.task_state() != task_state_) {
      state_ = s.state();
      task_state_ = s.task_state();
      out_ << (client_.json ? statusJson(s).dump() : stateLine(s)) << "\n" << std::flush;
    }
    contacts(s);
    loop_ = s.loop();
    return false;
  }

  int result(std::ostream& err) {
    const bool ok = !refused_ && outcome_ == "succeeded";
    closeOutput(err);
    if (client_.json) {
      out_ << config::Json{{"type", "result"},   {"goal_id", id_},        {"succeeded", ok},
                           {"refused", refused_}, {"outcome", outcome_},  {"cause", reason_},
                           {"record", record_},   {"flight_record", flight_record_}}.dump()
           << "\n";
    } else if (refused_) {
      err << "graspctl goal: graspd refused goal " << id_ << ": " << reason_ << "\n";
    } else {
      out_ << "goal " << id_ << " " << (ok ? "succeeded" : outcome_) << (reason_.empty() ? "" : ": " + reason_) << "\n";
      if (!record_.empty()) out_ << "record: " << record_ << "\n";
      if (!flight_record_.empty()) out_ << "flight record: " << flight_record_ << "\n";
      if (options_.output) out_ << "output: " << *options_.output << " (plan.txt, plan.svg, run.svg, run.jsonl)\n";
      char line[160];
      std::snprintf(line, sizeof line, "loop: wake latency p99 %.0f µs, max %.0f µs; execution p99 %.0f µs; %llu overruns in %llu cycles\n",
                    loop_.wake_latency_p99() * 1e6, loop_.wake_latency_max() * 1e6, loop_.execution_p99() * 1e6,
                    static_cast<unsigned long long>(loop_.overruns()), static_cast<unsigned long long>(loop_.cycles()));
      out_ << line;
    }
    return ok ? 0 : 3;
  }
  const std::string& state() const { return state_; }
  // --output: the plot of what was seen so far (also when graspd stops answering).
  void closeOutput(std::ostream& err) {
    if (options_.output && run_.is_open()) keepRun(err);
  }

 private:
  std::string outputFile(const std::string& name) const { return (std::filesystem::path(*options_.output) / name).string(); }

  void keepPlan(const graspd::GraspPlan& p) {
    std::ofstream(outputFile("plan.json")) << planJson(p).dump(2) << "\n";
    const auto shown = dds::plannedGraspForDisplay(p, request_.hand.model, request_.object.pose);
    if (!shown) return;
    std::ofstream table(outputFile("plan.txt"));
    writePlanTable(request_, *shown, table);
    std::ofstream svg(outputFile("plan.svg"));
    writePlanSvg(request_, *shown, svg);
  }

  // The run's plot, and the grasp record beside it when graspd wrote it on this machine.
  void keepRun(std::ostream& err) {
    run_.close();
    std::ofstream svg(outputFile("run.svg"));
    plot_.writeSvg(svg, "goal " + id_ + ": " + (refused_ ? "refused" : outcome_));
    std::error_code ec;
    if (record_.empty() || !std::filesystem::exists(record_, ec)) return;
    const std::filesystem::path copy = std::filesystem::path(*options_.output) / std::filesystem::path(record_).filename();
    if (!std::filesystem::equivalent(std::filesystem::path(record_).parent_path(), *options_.output, ec))
      std::filesystem::copy_file(record_, copy, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) err << "graspctl goal: cannot copy the grasp record " << record_ << ": " << ec.message() << "\n";
  }

  void contacts(const graspd::GraspStatus& s) {
    contact_.resize(s.fingers().size(), false);
    for (std::size_t f = 0; f < s.fingers().size(); ++f) {
      const graspd::FingerStatus& fs = s.fingers()[f];
      if (fs.contact() && !contact_[f] && !client_.json)
        out_ << "  contact: " << fs.finger() << (fs.point_valid() ? " at " + millimetres(fs.contact_point()) : "") << "\n";
      contact_[f] = fs.contact();
    }
  }

  std::string id_;
  const config::PlanRequest& request_;
  const ClientOptions& client_;
  const GoalCommandOptions& options_;
  std::ostream& out_;
  std::string state_, outcome_, reason_, record_, flight_record_;
  long task_state_ = -1;
  std::vector<bool> contact_;
  std::ofstream run_;  // --output: every message of the goal
  RunPlot plot_;
  bool refused_ = false;
  graspd::LoopStatistics loop_;
  long forces_state_ = -1;
  bool forces_feasible_ = false;
  Clock::time_point forces_printed_;
};

// The goal of the request file, with the command line's options; nothing on a bad file.
std::optional<GoalFromFile> goalFromFile(const std::string& path, const std::string& id, const GoalCommandOptions& options,
                                         bool notes, std::ostream& err) {
  GoalFromFile g;
  try {
    g.request = config::readPlanRequest(path);  // the planner's validation, before anything is sent
    dds::GoalFromRequest built = dds::graspGoal(config::readDocumentFile(path), id);
    g.goal = built.goal;
    if (notes)
      for (const std::string& note : built.notes) err << "graspctl goal: " << note << "\n";
  } catch (const std::exception& e) {
    err << "graspctl goal: " << e.what() << "\n";
    return std::nullopt;
  }
  if (options.plan_file) {
    try {
      worker::PlanAnswer answer;
      answer.goal_name = id;
      answer.plan = config::plannedGraspFromFile(config::readDocumentFile(*options.plan_file), g.request);
      g.goal.options().use_plan(true);
      g.goal.options().plan(dds::planMessage(id, answer, g.request.hand.model));
    } catch (const std::exception& e) {
      err << "graspctl goal: --plan " << *options.plan_file << ": " << e.what() << "\n";
      return std::nullopt;
    }
  }
  g.goal.options().skip_task(options.skip_task);
  g.goal.options().pose_source(options.pose_source);
  if (options.hold_time) g.goal.options().hold_time(*options.hold_time);
  if (options.center_of_mass) {
    g.goal.uncertainty().center_of_mass_given(true);
    g.goal.uncertainty().center_of_mass_uncertainty(*options.center_of_mass);
  }
  return g;
}

// Reads plans, forces and statuses until the goal ends or graspd, the time-out or the user
// stops it; returns the exit status.
int follow(DaemonClient& daemon, GoalFollower& follower, const std::string& id, std::uint32_t refusals_before,
           const GoalCommandOptions& options, std::ostream& err) {
  const auto started = Clock::now();
  auto heard = Clock::now();
  auto stop = [&](const std::string& why, int code) {
    err << "graspctl goal: " << why << "\n";
    follower.closeOutput(err);
    return code;
  };
  while (true) {
    graspd::GraspPlan plan;
    while (daemon.takePlan(plan)) follower.plan(plan);
    graspd::GraspForces forces;
    while (daemon.takeForces(forces)) follower.forces(forces);
    graspd::GraspRefusal refusal;
    while (daemon.takeRefusal(refusal))
      if (refusal.message() == graspd::REFUSED_GOAL && refusal.goal_id() == id) return follower.refused(refusal.reason(), err);
    graspd::GraspResult result;
    while (daemon.takeResult(result))
      if (result.goal_id() == id) {
        follower.ended(result);
        return follower.result(err);
      }
    graspd::GraspStatus status;
    if (daemon.nextStatus(status, 0.05)) {
      heard = Clock::now();
      if (follower.status(status, refusals_before)) return follower.result(err);
    }
    const std::string state = follower.state().empty() ? "not yet taken" : follower.state();
    if (interrupted.load()) return stop("interrupted; goal " + id + " goes on (graspctl abort stops it)", 130);
    if (secondsSince(heard) > options.silence_timeout)
      return stop("graspd stopped answering (no status for " + std::to_string(static_cast<int>(options.silence_timeout)) +
                      " s; the goal was " + state + ")", 4);
    if (options.timeout > 0.0 && secondsSince(started) > options.timeout)
      return stop("time-out after " + std::to_string(options.timeout) + " s; goal " + id + " is still " + state +
                      " (graspctl abort stops it)", 4);
  }
}

}  // namespace

int runGoal(const std::string& path, const ClientOptions& client, const GoalCommandOptions& options, std::ostream& out,
            std::ostream& err) {
  const std::string id = options.id.empty() ? defaultId(path) : options.id;
  const std::optional<GoalFromFile> g = goalFromFile(path, id, options, !client.json, err);
  if (!g) return 1;
  std::unique_ptr<GoalFollower> follower;
  try {
    follower = std::make_unique<GoalFollower>(id, g->request, client, options, out);
  } catch (const std::exception& e) {
    err << "graspctl goal: --output: " << e.what() << "\n";
    return 1;
  }
  installInterruptHandler();
  DaemonClient daemon(client, ClientUse::Goal);
  graspd::GraspStatus status;
  // graspd's reader of goals and its writer of results: a goal whose end could not be heard is not sent.
  if (!daemon.waitForGraspd(dds::Topic::Goal, client.connect_timeout) ||
      !daemon.waitForGraspd(dds::Topic::Result, client.connect_timeout) ||
      !daemon.nextStatus(status, client.connect_timeout)) {
    err << "graspctl goal: " << (interrupted.load() ? "interrupted" : daemon.noAnswer(client.connect_timeout)) << "\n";
    return interrupted.load() ? 130 : 4;
  }
  if (!daemon.send(g->goal)) {
    err << "graspctl goal: the goal could not be written to graspd/goal\n";
    return 4;
  }
  if (!client.json) out << "goal " << id << " sent to graspd on DDS domain " << client.domain << "\n";
  return follow(daemon, *follower, id, status.refusals(), options, err);
}

}  // namespace graspd::graspctl
