// `graspctl goal FILE`: sends a goal to graspd over DDS and follows it to its end.
//
// FILE is a plan request, the format of `graspctl plan` (docs/graspctl-plan.md); it is validated
// here with the planner's own request validation before it is sent, and graspd validates it
// again against its configuration. Printed as the goal runs: graspd's state changes, the plan (a
// table like the seed's Fig. 7.6, and with --plan-svg a drawing), each finger's contact stop,
// every force solution, and the end: the outcome, its cause and the grasp record. --json prints
// the same as JSON Lines (one object per status change, plan, forces and the result). --output DIR
// keeps everything of the run in one folder, with the plot of the run (run_plot.hpp).
//
// --plan PLAN.json sends a plan made before by `graspctl plan` with the goal: graspd checks it and
// executes it instead of planning.
//
// Exit status: 0 the goal succeeded; 1 a bad request or plan file; 3 graspd refused the goal or it did not
// succeed (the reason is printed); 4 no graspd answered, it stopped answering, or --timeout ran
// out (the goal goes on: `graspctl abort` stops it); 130 interrupted (the goal goes on).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "daemon_client.hpp"

namespace graspd::graspctl {

struct GoalCommandOptions {
  std::string id;                        // empty: the file's name and the time
  bool skip_task = false;
  std::optional<double> hold_time;       // s in HOLDING and each task state
  std::optional<double> center_of_mass;  // m, overrides the task's centre-of-mass uncertainty
  // Where the object is: the file's object.pose, where graspd last put it down, or the newest
  // graspd/object_pose sample.
  graspd::ObjectPoseSource pose_source = graspd::POSE_FROM_GOAL;
  // A plan file of `graspctl plan` for this request (config/plan_file.hpp): sent with the goal,
  // which graspd then executes without planning.
  std::optional<std::string> plan_file;
  std::optional<std::string> plan_svg;   // draw the plan here when it arrives
  // One folder for the run: plan.json, plan.txt (the table), plan.svg, run.jsonl (every
  // message), run.svg (RunPlot) and a copy of the grasp record when graspd's path is readable.
  std::optional<std::string> output;
  double timeout = 0.0;                  // s for the whole goal; 0: graspd's own time-outs only
  double silence_timeout = 3.0;          // s without any status: graspd stopped answering
};

int runGoal(const std::string& path, const ClientOptions& client, const GoalCommandOptions& options, std::ostream& out,
            std::ostream& err);

}  // namespace graspd::graspctl
