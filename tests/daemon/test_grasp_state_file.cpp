// graspd's state file (service/grasp_state_file.hpp), read as a restart reads it: what was
// written comes back; a file that is too large, not JSON, of another format, with a non-unit
// quaternion, a NaN or the wrong number of joints says "an object may be in the hand" without
// poses (graspd then starts in HELD and refuses a release it cannot place); no file says nothing.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "scratch_directory.hpp"
#include "service/grasp_state_file.hpp"

namespace {

using graspd::service::GraspStateRecord;
using graspd::service::readGraspState;

constexpr int kJoints = 15;

GraspStateRecord heldRecord() {
  graspd::sequencer::HeldObject h;
  h.goal_id = "seed";
  h.poses_known = true;
  h.put_down = Eigen::Translation3d(0.55, 0.0, 0.30) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  h.pregrasp = Eigen::Isometry3d(Eigen::Translation3d(0.47, 0.0, 0.30));
  h.above = Eigen::Isometry3d(Eigen::Translation3d(0.47, 0.0, 0.40));
  h.opening = Eigen::VectorXd::LinSpaced(kJoints, 0.0, 1.4);
  return {"HOLDING", "seed", h};
}

void write(const graspd::testing::ScratchDirectory& dir, const std::string& text) {
  std::ofstream(dir.file(graspd::service::kGraspStateFileName)) << text;
}

}  // namespace

TEST_CASE("The state file gives back the held object's poses as they were written") {
  graspd::testing::ScratchDirectory dir("state");
  CHECK_FALSE(readGraspState(dir.path(), kJoints));  // no file: nothing is known to be held
  const GraspStateRecord written = heldRecord();
  write(dir, graspd::service::graspStateJson(written).dump());
  const auto read = readGraspState(dir.path(), kJoints);
  REQUIRE(read);
  REQUIRE(read->held);
  CHECK(read->state == "HOLDING");
  CHECK(read->held->poses_known);
  CHECK(read->held->goal_id == "seed");
  CHECK(read->held->put_down.isApprox(written.held->put_down, 1e-12));
  CHECK(read->held->above.translation().z() == 0.40);
  CHECK(read->held->opening[kJoints - 1] == Approx(1.4));
  write(dir, graspd::service::graspStateJson({"IDLE", "seed", std::nullopt}).dump());
  const auto empty = readGraspState(dir.path(), kJoints);
  REQUIRE(empty);
  CHECK_FALSE(empty->held);
}

TEST_CASE("A state file that is hostile or damaged says an object may be held, without poses") {
  graspd::testing::ScratchDirectory dir("state");
  std::string good = graspd::service::graspStateJson(heldRecord()).dump();
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    REQUIRE(at != std::string::npos);
    return s.replace(at, from.size(), to);
  };
  const std::string cases[] = {
      std::string(70 * 1024, ' ') + good,                         // beyond 64 KiB
      "{\"format\": \"graspd-state 1\", \"state\": ",               // cut short
      replaced("graspd-state 1", "graspd-state 9"),                // another format
      replaced("\"orientation\":[", "\"orientation\":[2.0,"),       // five numbers for four
      replaced("\"orientation\":[1.0,", "\"orientation\":[2.0,"),    // ‖q‖ = 2: not unit
      replaced("0.55", "NaN"),                                     // not JSON's number
      replaced("0.55", "1e999"),                                   // not finite
      graspd::service::graspStateJson([] {
        GraspStateRecord r = heldRecord();
        r.held->opening = Eigen::VectorXd::Zero(kJoints - 1);      // a joint short
        return r;
      }())
          .dump(),
  };
  for (const std::string& text : cases) {
    CAPTURE(text.substr(0, 120));
    write(dir, text);
    const auto read = readGraspState(dir.path(), kJoints);
    REQUIRE(read);
    REQUIRE(read->held);
    CHECK_FALSE(read->held->poses_known);
    CHECK_THAT(read->held->since, Catch::Contains("unreadable"));
  }
}
