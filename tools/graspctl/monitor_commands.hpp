// The graspctl commands that look at graspd or steer the goal that runs, over DDS:
//   watch            one line per state change, the plans, force solutions and goal results as
//                    they come, and a compact live line (contacts, normal forces, joint angles,
//                    loop timing) every --interval; until Ctrl-C or --duration
//   status           the newest status, once
//   abort, release, reset
//                    one GraspCommand; graspctl waits until graspd acts on it (its state
//                    changes) or refuses it, and says which
// --json prints JSON Lines instead. Exit status: 0 done; 3 graspd refused the command; 4 no
// graspd answered (or, for a command, nothing changed within --timeout).
#pragma once

#include <iosfwd>
#include <string>

#include "daemon_client.hpp"

namespace graspd::graspctl {

struct WatchOptions {
  double interval = 0.5;  // s between live lines
  double duration = 0.0;  // s; 0: until interrupted
};
int runWatch(const ClientOptions& client, const WatchOptions& options, std::ostream& out, std::ostream& err);

int runStatus(const ClientOptions& client, std::ostream& out, std::ostream& err);

struct CommandOptions {
  graspd::CommandKind kind = graspd::COMMAND_ABORT;
  std::string goal_id;    // empty: whatever runs
  double timeout = 5.0;   // s for graspd to act on it
};
int runCommand(const ClientOptions& client, const CommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace graspd::graspctl
