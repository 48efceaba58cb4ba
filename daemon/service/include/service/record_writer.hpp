// RecordWriter: graspd's files written on a thread of their own, so that no fsync holds up the
// supervisor (whose status must show a fault within 20 ms of the loop's latch): the flight
// record of a fault (the recorder's last cycles, copied here, not on the supervisor), the grasp
// record of every goal, and the state file (grasp_state_file.hpp), whose newest version replaces
// any not yet written. Jobs are written in the order given; what was written (or why not) comes
// back through pollFromSupervisor, for the supervisor to publish.
//
// Threads: the ...FromSupervisor calls and pollFromSupervisor from the ONE supervisor thread;
// they hold a mutex only to queue or take. stop() writes what is queued, then joins.
#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "config/json_fields.hpp"
#include "control/flight_recorder.hpp"
#include "records/record_directory.hpp"
#include "service/grasp_state_file.hpp"

namespace graspd::service {

struct WrittenRecord {
  enum class Kind { Flight, Grasp } kind = Kind::Grasp;
  std::string goal_id;
  std::string path;   // the file written
  std::string error;  // or why it was not
};

class RecordWriter {
 public:
  // At most this many flight and grasp records wait; beyond, a record is refused (logged by the caller).
  static constexpr std::size_t kMaxQueued = 32;

  RecordWriter(records::RecordDirectory& records, const control::FlightRecorder& recorder, std::string state_directory,
               std::vector<std::string> state_names);
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  void start();
  void stop();  // writes everything queued, then joins

  // False when kMaxQueued records already wait.
  [[nodiscard]] bool flightFromSupervisor(const std::string& goal_id, const std::string& cause,
                                          std::vector<std::string> notes);
  [[nodiscard]] bool graspFromSupervisor(const std::string& goal_id, config::Json record);
  void stateFromSupervisor(const GraspStateRecord& state);
  bool pollFromSupervisor(WrittenRecord& out);
  // Writes the state file now, on the calling thread (start-up and the last words of shutdown).
  void writeStateNow(const GraspStateRecord& state);

 private:
  struct Job {
    WrittenRecord::Kind kind = WrittenRecord::Kind::Grasp;
    std::string goal_id, cause;
    std::vector<std::string> notes;
    config::Json record;
  };
  void run();
  WrittenRecord write(const Job& job);

  records::RecordDirectory& records_;
  const control::FlightRecorder& recorder_;
  std::string state_directory_;
  std::vector<std::string> state_names_;
  std::mutex mutex_;  // guards the fields below (never held while writing)
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  std::optional<GraspStateRecord> state_;  // the newest state not yet written
  std::deque<WrittenRecord> written_;
  bool running_ = false;
  std::thread thread_;
};

}  // namespace graspd::service
