// graspd's record writer thread; see record_writer.hpp.
#include "service/record_writer.hpp"

#include <pthread.h>

#include <filesystem>

#include "records/atomic_file.hpp"

namespace graspd::service {

RecordWriter::RecordWriter(records::RecordDirectory& records, const control::FlightRecorder& recorder,
                           std::string state_directory, std::vector<std::string> state_names)
    : records_(records), recorder_(recorder), state_directory_(std::move(state_directory)), state_names_(std::move(state_names)) {
  std::filesystem::create_directories(state_directory_);
}

RecordWriter::~RecordWriter() { stop(); }

void RecordWriter::start() {
  std::lock_guard lock(mutex_);
  if (running_) return;
  running_ = true;
  thread_ = std::thread([this] {
    pthread_setname_np(pthread_self(), "graspd_records");
    run();
  });
}

void RecordWriter::stop() {
  {
    std::lock_guard lock(mutex_);
    if (!running_) return;
    running_ = false;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool RecordWriter::flightFromSupervisor(const std::string& goal_id, const std::string& cause, std::vector<std::string> notes) {
  {
    std::lock_guard lock(mutex_);
    if (jobs_.size() >= kMaxQueued) return false;
    jobs_.push_back(Job{WrittenRecord::Kind::Flight, goal_id, cause, std::move(notes), {}});
  }
  wake_.notify_one();
  return true;
}

bool RecordWriter::graspFromSupervisor(const std::string& goal_id, config::Json record) {
  {
    std::lock_guard lock(mutex_);
    if (jobs_.size() >= kMaxQueued) return false;
    jobs_.push_back(Job{WrittenRecord::Kind::Grasp, goal_id, {}, {}, std::move(record)});
  }
  wake_.notify_one();
  return true;
}

void RecordWriter::stateFromSupervisor(const GraspStateRecord& state) {
  {
    std::lock_guard lock(mutex_);
    state_ = state;
  }
  wake_.notify_one();
}

bool RecordWriter::pollFromSupervisor(WrittenRecord& out) {
  std::lock_guard lock(mutex_);
  if (written_.empty()) return false;
  out = std::move(written_.front());
  written_.pop_front();
  return true;
}

void RecordWriter::writeStateNow(const GraspStateRecord& state) {
  records::writeFileAtomically(state_directory_, kGraspStateFileName, graspStateJson(state).dump(2) + "\n");
}

WrittenRecord RecordWriter::write(const Job& job) {
  WrittenRecord w{job.kind, job.goal_id, {}, {}};
  try {
    w.path = job.kind == WrittenRecord::Kind::Flight
                 ? records_.writeFlightRecord(recorder_.copyFromNonRt(), job.cause, state_names_, job.notes)
                 : records_.writeGraspRecord(job.record, job.goal_id);
  } catch (const std::exception& e) {
    w.error = e.what();
  }
  return w;
}

void RecordWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return !running_ || !jobs_.empty() || state_; });
    // The state file first: it is what a restart reads, and the newest version is all it needs.
    if (std::optional<GraspStateRecord> state = std::exchange(state_, std::nullopt)) {
      lock.unlock();
      std::string error;
      try {
        writeStateNow(*state);
      } catch (const std::exception& e) {
        error = e.what();
      }
      lock.lock();
      if (!error.empty()) written_.push_back(WrittenRecord{WrittenRecord::Kind::Grasp, state->goal, {}, "state file: " + error});
      continue;
    }
    if (!jobs_.empty()) {
      const Job job = std::move(jobs_.front());
      jobs_.pop_front();
      lock.unlock();
      WrittenRecord w = write(job);
      lock.lock();
      written_.push_back(std::move(w));
      continue;
    }
    if (!running_) return;
  }
}

}  // namespace graspd::service
