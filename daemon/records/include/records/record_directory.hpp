// RecordDirectory: graspd's record directory (/var/lib/graspd under systemd): a JSON record of
// every finished grasp (goal, plan, contacts, forces, outcome, timing) and a flight-recorder
// dump (CSV, one row per control cycle) on every fault, each written atomically
// (atomic_file.hpp). Names sort by time: grasp-YYYYMMDDTHHMMSS.mmmZ-<goal>.json,
// flight-YYYYMMDDTHHMMSS.mmmZ-<cause>.csv; the oldest flight dumps beyond `keep` are removed.
// Supervisor thread only (blocking I/O).
#pragma once

#include <string>
#include <vector>

#include "config/json_fields.hpp"
#include "control/flight_recorder.hpp"

namespace graspd::records {

class RecordDirectory {
 public:
  // Creates the directory if needed and clears interrupted writes. Throws std::system_error.
  RecordDirectory(std::string directory, int flight_records_kept);

  const std::string& path() const { return directory_; }
  // Each returns the file's path.
  std::string writeGraspRecord(const config::Json& record, const std::string& goal_id);
  // The file opens with '#' lines: the cause in full, then each of notes (the devices' health);
  // its name carries the cause's first word (up to ':' or 48 characters).
  std::string writeFlightRecord(const std::vector<control::CycleRecord>& cycles, const std::string& cause,
                                const std::vector<std::string>& state_names, const std::vector<std::string>& notes = {});

  // The CSV of a flight record (header + one row per cycle), for tests and tools.
  static std::string flightCsv(const std::vector<control::CycleRecord>& cycles,
                               const std::vector<std::string>& state_names);

 private:
  void prune();
  std::string directory_;
  int keep_;
};

// A name safe for a file: letters, digits, '-', '_' and '.' kept, anything else '_'.
std::string fileSafe(const std::string& text);
// UTC now as YYYYMMDDTHHMMSS.mmmZ.
std::string utcStamp();

}  // namespace graspd::records
