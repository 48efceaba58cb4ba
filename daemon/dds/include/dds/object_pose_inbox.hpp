// ObjectPoseInbox: graspd's end of graspd/object_pose (graspd.idl's ObjectPoseSample; docs/dds.md,
// "Where the object is"). A perception node writes where it sees the object, at its own rate;
// graspd keeps only the newest sample, checked as it arrives, and a goal with POSE_FROM_TOPIC
// takes the object from it when the adapter reads the goal.
//
// Checks on arrival, each naming the sample's field (cheapest first, nothing costly before):
//   source       1 … 64 bytes of printable UTF-8
//   shape        one of the IDL's shapes; dimensions as many as it names, each finite and > 0
//   pose         finite position; unit quaternion (|‖q‖ − 1| ≤ 1e-6)
//   latency      finite, ≥ 0 s
// A sample that fails replaces the one before it all the same: the newest word of the node is
// that it cannot say, and a goal is then refused with that reason, not planned on an older pose.
// At the goal: the sample is at most max_age old, its latency and its time at graspd together.
//
// Frames and units: {W}, m, s; times on graspd's CLOCK_MONOTONIC (ns). Adapter thread only
// (not thread-safe); offer() never throws, observed() throws online::InvalidInput naming
// options.pose_source.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "graspd.h"
#include "sequencer/object_pose_source.hpp"

namespace graspd::dds {

// The object a sample describes, checked as above (`age` = the sample's latency); throws
// online::InvalidInput naming the sample's field.
sequencer::ObservedObject observedObject(const graspd::ObjectPoseSample& sample);

class ObjectPoseInbox {
 public:
  static constexpr std::size_t kSourceBytes = 64;

  // max_age: s, dds.object_pose_max_age, > 0.
  explicit ObjectPoseInbox(double max_age) : max_age_(max_age) {}

  // The newest sample, taken at received_ns. Returns "" when it passed its checks, else the
  // refusal ("pose.orientation: expected …"). Never throws.
  std::string offer(const graspd::ObjectPoseSample& sample, std::int64_t received_ns);

  // The object for a goal read at now_ns: the newest sample, if it passed and is fresh.
  sequencer::ObservedObject observed(std::int64_t now_ns) const;

  std::uint64_t received() const { return received_; }
  std::uint64_t refused() const { return refused_; }
  // The newest sample as the status shows it: its source (escaped), its age at now_ns (s: its
  // latency plus its time at graspd, or for a refused one its time at graspd alone; −1: none
  // yet) and its refusal ("" when it passed).
  const std::string& newestSource() const { return newest_source_; }
  double newestAge(std::int64_t now_ns) const;
  const std::string& newestRefusal() const { return newest_refusal_; }

 private:
  double max_age_;
  std::optional<sequencer::ObservedObject> newest_;  // empty: none yet, or the newest was refused
  std::string newest_refusal_;                       // why the newest was refused
  std::string newest_source_;                        // its source as sent (escaped), for the refusal
  std::int64_t received_ns_ = 0;                     // when the newest arrived
  std::uint64_t received_ = 0, refused_ = 0;         // samples since graspd started
};

}  // namespace graspd::dds
