// DaemonClient: graspctl's end of graspd's DDS interface (docs/dds.md) — a participant on the
// chosen domain with writers of graspd/goal and graspd/command and readers of graspd/status,
// graspd/plan, graspd/forces, graspd/refusal and graspd/result, the QoS of dds_participant.hpp. Used by
// `graspctl goal`, `watch`, `status`, `abort`, `release`, `reset`, `confirm-empty`. With
// DDS Security (ClientOptions::security) it is the identity of that role's folder.
//
// Goals and commands are volatile: a sample written before graspd's reader has matched is
// lost, so every send first waits for graspd (waitForGraspd) and a client says plainly when
// no graspd answered in time.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

#include "dds/dds_participant.hpp"
#include "graspd.h"

namespace graspd::graspctl {

struct ClientOptions {
  int domain = 0;             // DDS domain id, 0 … 232
  bool json = false;          // JSON Lines on stdout instead of text
  double connect_timeout = 10.0;  // s to find graspd
  // DDS Security: a role's folder as scripts/make_dds_pki.sh writes it (--security, or the
  // environment's GRASPD_DDS_SECURITY); empty: no security.
  std::string security;
};

// The participant's transport for these options (the --security folder's files, checked);
// throws std::runtime_error naming what is missing or unfit.
dds::TransportSettings transportOf(const ClientOptions& options);

// What a client command does with graspd, and so which endpoints it opens: watching opens the
// readers of status, plan and forces (and of results where its permissions allow: an
// observer's do not); a goal or a command opens every endpoint of the table above, the writer
// it sends with first (the refusal an observer's permissions give is of that one).
enum class ClientUse : std::uint8_t { Watch, Goal, Command };

// s of the steady clock since t: how long a client command has waited or heard nothing.
inline double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Set by SIGINT / SIGTERM while a client command runs (installInterruptHandler).
extern std::atomic<bool> interrupted;
void installInterruptHandler();

class DaemonClient {
 public:
  // Throws std::runtime_error: a --security folder whose files are missing or unfit, a
  // participant Fast DDS refused, or (Goal, Command) a writer of goals or commands this
  // identity's permissions do not allow — each naming what and why.
  DaemonClient(const ClientOptions& options, ClientUse use);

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
  bool results_ = false;  // a reader of graspd/result is open
};

}  // namespace graspd::graspctl
