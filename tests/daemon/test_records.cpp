// The record directory: records are written whole or not at all (temporary, fsync, rename), a
// crash mid-write leaves no half record, interrupted writes are cleared at start-up, and the
// flight record's CSV has one column per value and one row per cycle.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "records/atomic_file.hpp"
#include "records/record_directory.hpp"
#include "scratch_directory.hpp"

namespace fs = std::filesystem;
using graspd::records::RecordDirectory;

TEST_CASE("An atomic write leaves the whole file and no temporary", "[records]") {
  graspd::testing::ScratchDirectory dir("atomic");
  graspd::records::writeFileAtomically(dir.path(), "a.json", "{\"x\": 1}\n");
  std::ifstream in(dir.file("a.json"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text == "{\"x\": 1}\n");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.path().extension() == ".tmp" ? 100 : 1;
  CHECK(files == 1);
  CHECK_THROWS_WITH(graspd::records::writeFileAtomically(dir.file("missing"), "b.json", "x"),
                    Catch::Contains("cannot create " + dir.file("missing") + "/b.json"));
}

TEST_CASE("A writer killed mid-write leaves only whole records, and start-up clears its temporaries", "[records]") {
  graspd::testing::ScratchDirectory dir("crash");
  const std::string big(200000, 'x');
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    RecordDirectory records(dir.path(), 5);
    for (int n = 0;; ++n) records.writeGraspRecord(graspd::config::Json{{"n", n}, {"payload", big}}, "g" + std::to_string(n));
  }
  // Kill it once it has written at least one record (sanitized builds write slowly), mid-stream.
  for (int waited = 0; waited < 400; ++waited) {
    bool any = false;
    for (const auto& e : fs::directory_iterator(dir.path())) any = any || e.path().extension() == ".json";
    if (any) break;
    usleep(50000);
  }
  usleep(100000);
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  int records = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    const auto doc = graspd::config::Json::parse(in);  // throws on a half record
    CHECK(doc["payload"].get<std::string>().size() == big.size());
    ++records;
  }
  CHECK(records > 0);
  RecordDirectory reopened(dir.path(), 5);  // start-up: interrupted temporaries go
  for (const auto& e : fs::directory_iterator(dir.path())) CHECK(e.path().extension() != ".tmp");
}

TEST_CASE("The flight record has a header of named columns and one row per cycle, oldest first", "[records]") {
  std::vector<graspd::control::CycleRecord> cycles(3);
  for (int i = 0; i < 3; ++i) {
    cycles[static_cast<std::size_t>(i)].cycle = 10 + static_cast<std::uint64_t>(i);
    cycles[static_cast<std::size_t>(i)].joint_count = 15;
    cycles[static_cast<std::size_t>(i)].finger_count = 5;
    cycles[static_cast<std::size_t>(i)].sequencer_state = 2;
    cycles[static_cast<std::size_t>(i)].joint_position[14] = 0.25f * static_cast<float>(i);
  }
  const std::string csv = RecordDirectory::flightCsv(cycles, {"IDLE", "PLANNING", "REACHING"});
  std::istringstream in(csv);
  std::string header, row;
  std::getline(in, header);
  int columns = 1;
  for (char c : header) columns += c == ',';
  CHECK(columns == 11 + 4 * 15 + 5 + 3);
  CHECK(header.find(",q14,theta0,") != std::string::npos);
  int rows = 0;
  while (std::getline(in, row)) {
    CHECK(row.rfind(std::to_string(10 + rows) + ",", 0) == 0);
    CHECK(row.find(",REACHING,hold,none,") != std::string::npos);
    ++rows;
  }
  CHECK(rows == 3);
}

TEST_CASE("Only the newest flight records are kept", "[records]") {
  graspd::testing::ScratchDirectory dir("prune");
  RecordDirectory records(dir.path(), 2);
  for (int i = 0; i < 4; ++i) {
    (void)records.writeFlightRecord({}, "cause" + std::to_string(i), {});
    usleep(2000);  // distinct millisecond stamps
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  REQUIRE(names.size() == 2);
  CHECK(names[0].find("cause2") != std::string::npos);
  CHECK(names[1].find("cause3") != std::string::npos);
}
