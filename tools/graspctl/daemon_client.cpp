// graspctl's DDS participant; see daemon_client.hpp.
#include "daemon_client.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <optional>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "dds/fastdds_log.hpp"

namespace graspd::graspctl {

std::atomic<bool> interrupted{false};

namespace {

void onSignal(int) { interrupted.store(true); }

using Clock = std::chrono::steady_clock;

}  // namespace

void installInterruptHandler() {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

dds::TransportSettings transportOf(const ClientOptions& options) {
  dds::TransportSettings t{options.domain, {}, {}};
  if (options.security.empty()) return t;
  t.security = config::securityFilesIn(options.security);
  if (const auto problem = config::securityFilesProblem(t.security, "--security"))
    throw std::runtime_error("--security " + options.security + ": " + problem->message);
  return t;
}

DaemonClient::DaemonClient(const ClientOptions& options, ClientUse use)
    : options_(options), participant_(transportOf(options), "graspctl-" + std::to_string(getpid())) {
  // The readers every use needs.
  (void)participant_.reader(dds::Topic::Status);
  (void)participant_.reader(dds::Topic::Plan);
  (void)participant_.reader(dds::Topic::Forces);
  if (use == ClientUse::Watch) {
    // An observer's permissions refuse results: it watches without them, and Fast DDS's
    // message of the refusal is held back.
    std::optional<dds::FastDdsLog::QuietSpell> quiet;
    if (participant_.secured()) quiet.emplace();
    try {
      (void)participant_.reader(dds::Topic::Result);
      results_ = true;
    } catch (const std::runtime_error&) {
      if (!participant_.secured()) throw;
    }
    return;
  }
  // Writers first: a refusal of them is the one to say. Fast DDS's own lines of it are held
  // back; the message thrown says it once.
  std::optional<dds::FastDdsLog::QuietSpell> quiet;
  if (participant_.secured()) quiet.emplace();
  try {
    const bool goal = use == ClientUse::Goal;
    (void)participant_.writer(goal ? dds::Topic::Goal : dds::Topic::Command);
    (void)participant_.writer(goal ? dds::Topic::Command : dds::Topic::Goal);
    (void)participant_.reader(dds::Topic::Refusal);
    (void)participant_.reader(dds::Topic::Result);
    results_ = true;
  } catch (const std::runtime_error& e) {
    if (!participant_.secured()) throw;
    throw std::runtime_error(std::string(e.what()) + "; the certificate of --security " + options.security +
                             " is not an operator's: goals and commands are not sent");
  }
}

bool DaemonClient::waitForGraspd(dds::Topic topic, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  const bool ours_writes = topic == dds::Topic::Goal || topic == dds::Topic::Command;
  while (!interrupted.load()) {
    const int matched = ours_writes ? participant_.matchedReaders(topic) : participant_.matchedWriters(topic);
    if (matched > 0) return true;
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::string DaemonClient::noAnswer(double seconds) const {
  char s[32];
  std::snprintf(s, sizeof s, "%g", seconds);
  const std::string secured = options_.security.empty()
                                  ? "; if graspd runs with DDS Security, give --security with an operator's or observer's folder"
                                  : "; with --security " + options_.security + ": is graspd's identity of the same CA?";
  return "no graspd answers on DDS domain " + std::to_string(options_.domain) + " within " + s +
         " s (is it running, with dds.domain " + std::to_string(options_.domain) +
         "? `systemctl status graspd`, or --domain" + secured + ")";
}

bool DaemonClient::send(const graspd::GraspGoal& goal) {
  graspd::GraspGoal copy = goal;
  return participant_.writer(dds::Topic::Goal).write(&copy);
}

bool DaemonClient::send(const graspd::GraspCommand& command) {
  graspd::GraspCommand copy = command;
  return participant_.writer(dds::Topic::Command).write(&copy);
}

namespace {

// The next sample of `topic`'s reader within `seconds`, waiting on the reader (at most 0.1 s at a
// time, so that an interrupt is seen).
template <class Message>
bool nextSample(dds::DdsParticipant& participant, dds::Topic topic, Message& out, double seconds) {
  auto& reader = participant.reader(topic);
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (!interrupted.load()) {
    if (dds::takeNext(reader, out)) return true;
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0) return false;
    (void)dds::waitForData(reader, std::min(left, 0.1));
  }
  return false;
}

}  // namespace

bool DaemonClient::nextStatus(graspd::GraspStatus& out, double seconds) {
  return nextSample(participant_, dds::Topic::Status, out, seconds);
}

bool DaemonClient::nextForces(graspd::GraspForces& out, double seconds) {
  return nextSample(participant_, dds::Topic::Forces, out, seconds);
}

bool DaemonClient::takePlan(graspd::GraspPlan& out) { return dds::takeNext(participant_.reader(dds::Topic::Plan), out); }

bool DaemonClient::takeRefusal(graspd::GraspRefusal& out) {
  return dds::takeNext(participant_.reader(dds::Topic::Refusal), out);
}

bool DaemonClient::takeResult(graspd::GraspResult& out) {
  return results_ && dds::takeNext(participant_.reader(dds::Topic::Result), out);
}

bool DaemonClient::takeForces(graspd::GraspForces& out) {
  return dds::takeNext(participant_.reader(dds::Topic::Forces), out);
}

}  // namespace graspd::graspctl
