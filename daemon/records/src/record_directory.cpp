// graspd's record directory; see record_directory.hpp.
#include "records/record_directory.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "records/atomic_file.hpp"

namespace graspd::records {

namespace fs = std::filesystem;

std::string fileSafe(const std::string& text) {
  std::string out = text.empty() ? "unnamed" : text.substr(0, 64);
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return out;
}

std::string utcStamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[40];
  std::snprintf(text, sizeof text, "%04d%02d%02dT%02d%02d%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1,
                utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, static_cast<int>(ms));
  return text;
}

RecordDirectory::RecordDirectory(std::string directory, int flight_records_kept)
    : directory_(std::move(directory)), keep_(flight_records_kept) {
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) throw std::system_error(ec, "cannot create the record directory " + directory_);
  removeTemporaries(directory_);
}

std::string RecordDirectory::writeGraspRecord(const config::Json& record, const std::string& goal_id) {
  const std::string name = "grasp-" + utcStamp() + "-" + fileSafe(goal_id) + ".json";
  writeFileAtomically(directory_, name, record.dump(1) + "\n");
  return directory_ + "/" + name;
}

std::string RecordDirectory::flightCsv(const std::vector<control::CycleRecord>& cycles,
                                       const std::vector<std::string>& state_names) {
  std::ostringstream csv;
  const int joints = cycles.empty() ? 0 : cycles.front().joint_count;
  const int fingers = cycles.empty() ? 0 : cycles.front().finger_count;
  csv << "cycle,time_ns,wake_latency_ns,state,mode,fault,hand_status,tactile_status,arm_status,contacts,stopped";
  for (const char* v : {"q", "theta", "tau", "cmd"})
    for (int j = 0; j < joints; ++j) csv << "," << v << j;
  for (int f = 0; f < fingers; ++f) csv << ",load" << f;
  csv << ",wrist_x,wrist_y,wrist_z\n";
  for (const control::CycleRecord& r : cycles) {
    const std::string state = r.sequencer_state < state_names.size() ? state_names[r.sequencer_state] : "?";
    csv << r.cycle << "," << r.time_ns << "," << r.wake_latency_ns << "," << state << ","
        << control::toString(static_cast<control::HandMode>(r.mode)) << ","
        << control::toString(static_cast<control::LoopFault>(r.fault)) << "," << int(r.hand_status) << ","
        << int(r.tactile_status) << "," << int(r.arm_status) << "," << r.contacts << "," << r.stopped;
    for (const auto* values : {&r.joint_position, &r.motor_position, &r.joint_torque, &r.motor_command})
      for (int j = 0; j < joints; ++j) csv << "," << (*values)[static_cast<std::size_t>(j)];
    for (int f = 0; f < fingers; ++f) csv << "," << r.load[static_cast<std::size_t>(f)];
    csv << "," << r.wrist_position[0] << "," << r.wrist_position[1] << "," << r.wrist_position[2] << "\n";
  }
  return csv.str();
}

std::string RecordDirectory::writeFlightRecord(const std::vector<control::CycleRecord>& cycles,
                                               const std::string& cause,
                                               const std::vector<std::string>& state_names,
                                               const std::vector<std::string>& notes) {
  const std::string short_cause = cause.substr(0, std::min<std::size_t>(cause.find(':'), 48));
  const std::string name = "flight-" + utcStamp() + "-" + fileSafe(short_cause) + ".csv";
  std::string text = "# cause: " + cause + "\n";
  for (const std::string& note : notes) text += "# " + note + "\n";
  writeFileAtomically(directory_, name, text + flightCsv(cycles, state_names));
  prune();
  return directory_ + "/" + name;
}

void RecordDirectory::prune() {
  std::vector<fs::path> flights;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory_, ec))
    if (entry.path().filename().string().rfind("flight-", 0) == 0 && entry.path().extension() == ".csv")
      flights.push_back(entry.path());
  std::sort(flights.begin(), flights.end());
  for (std::size_t i = 0; i + static_cast<std::size_t>(keep_) < flights.size(); ++i) fs::remove(flights[i], ec);
}

}  // namespace graspd::records
