// The results of goals that ended, held until their records are written; see goal_results.hpp.
#include "dds/goal_results.hpp"

#include <string>

#include "dds/message_bounds.hpp"

namespace graspd::dds {

void GoalResults::ended(const service::ServiceEvent& event, std::int64_t now_ns) {
  if (waiting_.size() >= settings_.capacity) {
    for (Waiting& w : waiting_) {
      if (w.ready) continue;
      w.ready = true;  // the oldest still waiting goes out as it is
      break;
    }
  }
  Waiting w;
  w.result.goal_id(event.goal_id);
  w.result.state(std::string(sequencer::toString(event.state)));
  w.result.outcome(std::string(sequencer::toString(event.outcome)));
  w.result.cause(boundedFailure(event.text));
  w.deadline_ns = now_ns + settings_.record_wait_ns;
  waiting_.push_back(std::move(w));
}

// Records are written in the order they were queued, so the first result of that id still
// without one is the record's goal (ids may repeat from goal to goal).
void GoalResults::written(const service::ServiceEvent& event) {
  using Kind = service::ServiceEvent::Kind;
  const bool flight = event.kind == Kind::Fault;
  if (!flight && event.kind != Kind::Record) return;
  for (Waiting& w : waiting_) {
    if (w.ready || w.result.goal_id() != event.goal_id) continue;
    if (flight) {
      if (!w.result.flight_record().empty()) continue;
      w.result.flight_record(event.text);
    } else {
      w.result.record(event.text);
      w.ready = true;
    }
    return;
  }
}

bool GoalResults::takeReady(std::int64_t now_ns, graspd::GraspResult& out) {
  for (auto it = waiting_.begin(); it != waiting_.end(); ++it) {
    if (!it->ready && now_ns < it->deadline_ns) continue;
    out = std::move(it->result);
    waiting_.erase(it);
    return true;
  }
  return false;
}

}  // namespace graspd::dds
