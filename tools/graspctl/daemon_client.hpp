// DaemonClient: graspctl's end of graspd's DDS interface (docs/dds.md) — a participant on the
// chosen domain with writers of graspd/goal and graspd/command and readers of graspd/status,
// graspd/plan, graspd/forces, graspd/refusal and graspd/result, the QoS of dds_participant.hpp. Used by
// `graspctl goal`, `watch`, `status`, `abort`, `release`, `reset`, `confirm-empty`.
//
// Goals and commands are volatile: a sample written before graspd's reader has matched is
// lost, so every send first waits for graspd (waitForGraspd) and a client says plainly when
// no graspd answered in time.
#pragma once

#include <atomic>
#include <chrono>
#include <string>

#include "dds/dds_participant.hpp"
#include "graspd.h"

namespace graspd::graspctl {

struct ClientOptions {
  int domain = 0;             // DDS domain id, 0 … 232
  bool json = false;          // JSON Lines on stdout instead of text
  double connect_timeout = 10.0;  // s to find graspd
};

// s of the steady clock since t: how long a client command has waited or heard nothing.
inline double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Set by SIGINT / SIGTERM while a client command runs (installInterruptHandler).
extern std::atomic<bool> interrupted;
void installInterruptHandler();

class DaemonClient {
 public:
  explicit DaemonClient(const ClientOptions& options);  // throws std::runtime_error

  // Waits until graspd's reader of `topic` (a writer for graspd/status) matches ours; false on
  // time-out or interrupt.
  bool waitForGraspd(dds::Topic topic, double seconds);
  // "no graspd answers on DDS domain N within S s (…)".
  std::string noAnswer(double seconds) const;

  bool send(const graspd::GraspGoal& goal);
  bool send(const graspd::GraspCommand& command);
  // The next status within `seconds` (false: none came).
  bool nextStatus(graspd::GraspStatus& out, double seconds);
  bool takePlan(graspd::GraspPlan& out);
  bool takeForces(graspd::GraspForces& out);
  // The next forces sample within `seconds`, taken as soon as it arrives (false: none came).
  bool nextForces(graspd::GraspForces& out, double seconds);
  bool takeRefusal(graspd::GraspRefusal& out);
  bool takeResult(graspd::GraspResult& out);  // how a goal ended: one per accepted goal

 private:
  ClientOptions options_;
  dds::DdsParticipant participant_;
};

}  // namespace graspd::graspctl
