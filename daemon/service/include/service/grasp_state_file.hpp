// GraspStateFile: what graspd must not forget across a crash, a SIGKILL or a power cut — whether
// an object may be in the hand, and where it was taken — in its StateDirectory
// (/var/lib/graspd/grasp-state.json under systemd; state_directory in the configuration),
// written atomically (records/atomic_file.hpp) at every state change.
//
//   {"format": "graspd-state 1", "state": "HOLDING", "goal": "seed", "object_in_hand": true,
//    "held": {"put_down": {"position": [x, y, z], "orientation": [w, x, y, z]},
//             "pregrasp": {…}, "above": {…}, "opening": [rad per joint], "since": "…"}}
//
// Frames and units: wrist poses {H} in {W}, m, unit quaternions (w, x, y, z); joint angles rad.
// Reading is bounded (64 KiB) and checks every value (finite, unit quaternions, one angle per
// joint). A file that is there but unreadable says "an object may be in the hand" without poses:
// graspd then starts in HELD and refuses a release it cannot place (the operator confirms).
// Supervisor thread and the record writer; blocking I/O. write() throws std::system_error.
#pragma once

#include <optional>
#include <string>

#include "config/json_fields.hpp"
#include "sequencer/grasp_sequencer.hpp"

namespace graspd::service {

struct GraspStateRecord {
  std::string state;      // the sequencer state's name when written
  std::string goal;
  std::optional<sequencer::HeldObject> held;  // set: an object may be in the hand
};

inline constexpr const char* kGraspStateFileName = "grasp-state.json";

config::Json graspStateJson(const GraspStateRecord& record);

// The record in `directory`, nullopt when there is no file. `joints`: the hand's joint count.
std::optional<GraspStateRecord> readGraspState(const std::string& directory, int joints);

}  // namespace graspd::service
