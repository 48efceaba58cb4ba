// GoalResults: the graspd/result samples of goals that ended, each held until its grasp record
// is written, so that one reliable sample says how a goal ended and where its record is
// (docs/dds.md, "graspd/result"). The status says so too, but only until the next goal starts —
// and a goal waiting behind an abort starts within milliseconds, before the next 100 Hz status.
//
//   ended(Ended event)      a goal ended into IDLE or FAULT: its result waits for its record
//   written(Fault event)    the goal's flight record (a fault): kept in the result, still waiting
//   written(Record event)   the goal's grasp record: the result is ready
//   takeReady(now)          the next ready result, or one whose record did not come within
//                           record_wait (the write failed or was refused: graspd's log says why)
//
// Times: ns of CLOCK_MONOTONIC. Publisher thread only; allocates (strings): not for the loop.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>

#include "graspd.h"
#include "service/grasp_service.hpp"

namespace graspd::dds {

struct GoalResultSettings {
  // ns, the longest a result waits for its grasp record. Nominal 2 s: the record writer writes a
  // record in milliseconds; a record not there by then was not written.
  std::int64_t record_wait_ns = 2'000'000'000;
  // Results waiting at most; beyond, the oldest goes out without its record. Nominal 64: the
  // record writer holds at most 32 records (RecordWriter::kMaxQueued), so this is never reached
  // while records are written.
  std::size_t capacity = 64;
};

class GoalResults {
 public:
  explicit GoalResults(GoalResultSettings settings = {}) : settings_(settings) {}

  void ended(const service::ServiceEvent& event, std::int64_t now_ns);
  void written(const service::ServiceEvent& event);
  [[nodiscard]] bool takeReady(std::int64_t now_ns, graspd::GraspResult& out);
  std::size_t waiting() const { return waiting_.size(); }

 private:
  struct Waiting {
    graspd::GraspResult result;
    std::int64_t deadline_ns = 0;
    bool ready = false;
  };
  GoalResultSettings settings_;
  std::deque<Waiting> waiting_;  // in the order the goals ended
};

}  // namespace graspd::dds
