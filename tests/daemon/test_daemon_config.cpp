// graspd's configuration file: the default loads with its documented values; every error names
// the file, the line and the key path and says what is expected; unknown keys are errors; and
// `graspd --check-config` answers the same way, touching no hardware.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "config/daemon_config.hpp"
#include "config_variant.hpp"
#include "scratch_directory.hpp"
#include "support/config_paths.hpp"

using graspd::config::ConfigError;
using graspd::config::loadDaemonConfig;
using graspd::testing::configPath;
using namespace graspd::testing::config_variant;


TEST_CASE("The default configuration loads with its documented values in SI units", "[config][daemon]") {
  const auto c = loadDaemonConfig(configPath("graspd.yaml"));
  CHECK(c.loop.rate_hz == 1000.0);
  CHECK(c.loop.priority == 80);
  CHECK(c.hand_driver.plugin == "dlr_hit2");
  CHECK(c.arm_driver.plugin == "pa10");
  CHECK(c.tactile_driver.plugin == "tekscan");
  CHECK(c.hand.model.jointCount() == 15);
  // Degrees at the edge only: 5° of the open posture's flexions, 25°/s of closing.
  CHECK(c.sequence.open_posture[1] == Approx(5.0 * M_PI / 180.0));
  CHECK(c.limits.closing_speed == Approx(25.0 * M_PI / 180.0));
  REQUIRE(c.objects.size() == 1);
  CHECK(c.objects[0].name == "seed_cylinder");
  CHECK(c.objects[0].mass == 0.1);
  CHECK(c.dds.domain == 0);
  CHECK(c.record_directory == "/var/lib/graspd");
  CHECK(c.state_directory == "/var/lib/graspd");
  CHECK(c.timeouts.shutdown == 20.0);
  CHECK(c.sequence.grasp_attempts == 3);
  CHECK(c.dds.object_pose_max_age == 1.0);
  CHECK_FALSE(c.limits.pad_tilt_max);  // any tilt, as the seed
  CHECK(c.world == graspd::config::WorldKind::Hardware);
}

TEST_CASE("The shutdown's put-down bound fits inside the systemd unit's TimeoutStopSec", "[config][daemon]") {
  // SIGTERM with an object in the hand puts it down first (docs/faults.md, "Shutdown"); systemd
  // kills graspd at TimeoutStopSec, so the put-down and the rest of the stop must end before.
  std::ifstream unit(std::string(GRASPD_SOURCE_DIR) + "/systemd/graspd.service.in");
  REQUIRE(unit);
  double stop_s = -1.0;
  for (std::string line; std::getline(unit, line);)
    if (line.rfind("TimeoutStopSec=", 0) == 0) stop_s = std::stod(line.substr(15));
  REQUIRE(stop_s > 0.0);
  for (const char* file : {"graspd.yaml", "sim/graspd.yaml"}) {
    CAPTURE(file);
    const auto c = loadDaemonConfig(configPath(file));
    CHECK(c.timeouts.shutdown + 5.0 <= stop_s);  // 5 s for the hold, the threads and the drivers
  }
  // And the configuration cannot ask for more than the unit allows.
  graspd::testing::ScratchDirectory dir("config");
  CHECK_THROWS_WITH(loadDaemonConfig(variant(dir, "release: 20, shutdown: 20}", "release: 20, shutdown: 40}")),
                    Catch::Contains("timeouts_s.shutdown"));
}

TEST_CASE("An open posture left out is zero moved inside each joint's limits", "[config][daemon]") {
  // config/hands/dlr_hit2.yaml: abduction −15…15°, flexion_1 5…85°, flexion_2 5…65°.
  graspd::testing::ScratchDirectory dir("config");
  const auto path = variant(dir, "  open_posture_deg: [0, 5, 5]", "");
  const graspd::config::DaemonConfig c = graspd::config::loadDaemonConfig(path);
  REQUIRE(c.sequence.open_posture.size() == 15);
  for (int f = 0; f < 5; ++f) {
    CAPTURE(f);
    CHECK(c.sequence.open_posture[3 * f] == 0.0);
    CHECK(c.sequence.open_posture[3 * f + 1] == Approx(5.0 * M_PI / 180.0).margin(1e-12));
    CHECK(c.sequence.open_posture[3 * f + 2] == Approx(5.0 * M_PI / 180.0).margin(1e-12));
  }
}

TEST_CASE("Each configuration error names the file, the line and the key path", "[config][daemon]") {
  graspd::testing::ScratchDirectory dir("config");
  SECTION("an unknown key") {
    const auto path = variant(dir, "  lock_memory: true", "  lock_memory: true\n  lock_memroy: false");
    const ConfigError e = errorOf(path);
    CHECK(e.file() == path);
    CHECK(e.line() == lineOf(path, "lock_memroy"));
    CHECK(e.key() == "loop.lock_memroy");
    CHECK(std::string(e.what()).find("unknown key; expected one of: rate_hz, priority") != std::string::npos);
  }
  SECTION("a priority the kernel's watchdogs need") {
    const auto path = variant(dir, "  priority: 80", "  priority: 99");
    const ConfigError e = errorOf(path);
    CHECK(e.key() == "loop.priority");
    CHECK(e.line() == lineOf(path, "priority: 99"));
    CHECK(std::string(e.what()) == path + ":" + std::to_string(e.line()) + ": loop.priority: expected a number in [1, 98], got 99");
  }
  SECTION("a driver left out") {
    const auto path = variant(dir, "  tactile:\n    plugin: tekscan", "  touch:\n    plugin: tekscan");
    const ConfigError e = errorOf(path);
    CHECK(e.key() == "drivers.touch");
  }
  SECTION("a hysteresis band the wrong way round") {
    const auto path = variant(dir, "  off_load: 15", "  off_load: 45");
    const ConfigError e = errorOf(path);
    CHECK(e.key() == "contact.off_load");
    CHECK(std::string(e.what()).find("less than contact.on_load") != std::string::npos);
  }
  SECTION("an open posture outside the joint limits") {
    const auto path = variant(dir, "open_posture_deg: [0, 5, 5]", "open_posture_deg: [0, 2, 5]");
    const ConfigError e = errorOf(path);
    CHECK(e.key() == "sequence.open_posture_deg[1]");
    CHECK(std::string(e.what()).find("outside the joint limits of flexion_1") != std::string::npos);
  }
  SECTION("closings per goal: none, or a fraction") {
    const ConfigError none = errorOf(variant(dir, "  grasp_attempts: 3", "  grasp_attempts: 0"));
    CHECK(none.key() == "sequence.grasp_attempts");
    CHECK(std::string(none.what()).find("expected a number in [1, 5], got 0") != std::string::npos);
    const ConfigError fraction = errorOf(variant(dir, "  grasp_attempts: 3", "  grasp_attempts: 2.5"));
    CHECK(fraction.key() == "sequence.grasp_attempts");
    CHECK(std::string(fraction.what()).find("expected an integer") != std::string::npos);
  }
  SECTION("a pad tilt of nothing or beyond a half turn; 60° is taken in radians") {
    const std::string line = "  # pad_tilt_max_deg: 90";
    for (const char* tilt : {"0", "-10", "181"}) {
      const ConfigError e = errorOf(variant(dir, line, std::string("  pad_tilt_max_deg: ") + tilt));
      CHECK(e.key() == "limits.pad_tilt_max_deg");
      CHECK(std::string(e.what()).find("expected a number in [1, 180]") != std::string::npos);
    }
    const auto c = loadDaemonConfig(variant(dir, line, "  pad_tilt_max_deg: 60"));
    REQUIRE(c.limits.pad_tilt_max);
    CHECK(*c.limits.pad_tilt_max == Approx(M_PI / 3).epsilon(1e-15));
  }
  SECTION("a fingertip contact sphere: none unless asked, only with a pad tilt, at most 2 cm") {
    CHECK(loadDaemonConfig(variant(dir, "  # pad_tilt_max_deg: 90", "  # pad_tilt_max_deg: 90")).limits.fingertip_contact_radius == 0.0);
    const ConfigError alone = errorOf(variant(dir, "  # pad_tilt_max_deg: 90", "  fingertip_contact_radius: 0.003"));
    CHECK(alone.key() == "limits.fingertip_contact_radius");
    CHECK(std::string(alone.what()).find("needs limits.pad_tilt_max_deg") != std::string::npos);
    for (const char* radius : {"-0.001", "0.021", "\"3 mm\""}) {
      const ConfigError e = errorOf(variant(dir, "  # pad_tilt_max_deg: 90", std::string("  pad_tilt_max_deg: 70\n  fingertip_contact_radius: ") + radius));
      CAPTURE(radius);
      CHECK(e.key() == "limits.fingertip_contact_radius");
    }
    const auto c = loadDaemonConfig(variant(dir, "  # pad_tilt_max_deg: 90", "  pad_tilt_max_deg: 70\n  fingertip_contact_radius: 0.003"));
    CHECK(c.limits.fingertip_contact_radius == 0.003);
  }
  SECTION("the plan's force check is true or false, and off unless asked") {
    CHECK_FALSE(loadDaemonConfig(variant(dir, "  # pad_tilt_max_deg: 90", "  # pad_tilt_max_deg: 90")).limits.plan_held_forces);
    for (const char* value : {"yes", "1", "\"true\""}) {
      const ConfigError e = errorOf(variant(dir, "  # pad_tilt_max_deg: 90", std::string("  plan_held_forces: ") + value));
      CHECK(e.key() == "limits.plan_held_forces");
      CHECK(std::string(e.what()).find("expected true or false") != std::string::npos);
    }
    CHECK(loadDaemonConfig(variant(dir, "  # pad_tilt_max_deg: 90", "  plan_held_forces: true")).limits.plan_held_forces);
  }
  SECTION("an object pose that may be any age, or a negative one") {
    const std::string line = "object_pose_max_age: 1.0";
    for (const char* age : {"0", "-1", "61"}) {
      const ConfigError e = errorOf(variant(dir, line, std::string("object_pose_max_age: ") + age));
      CHECK(e.key() == "dds.object_pose_max_age");
      CHECK(std::string(e.what()).find("expected a number in [0.01, 60]") != std::string::npos);
    }
  }
  SECTION("a non-number") {
    const auto path = variant(dir, "  rate_hz: 1000", "  rate_hz: fast");
    const ConfigError e = errorOf(path);
    CHECK(e.key() == "loop.rate_hz");
    CHECK(e.line() == lineOf(path, "rate_hz: fast"));
  }
  SECTION("an object of the library with a bad size") {
    const auto path = variant(dir, "dimensions: {radius: 0.0225, height: 0.13}, mass: 0.1", "dimensions: {radius: -0.0225, height: 0.13}, mass: 0.1");
    const ConfigError e = errorOf(path);
    CHECK(e.key().rfind("objects.seed_cylinder.", 0) == 0);
  }
  SECTION("YAML that does not parse") {
    const auto path = variant(dir, "  rate_hz: 1000", "  rate_hz: [1000");
    const ConfigError e = errorOf(path);
    CHECK(std::string(e.what()).find("not valid YAML") != std::string::npos);
  }
}

TEST_CASE("graspd --check-config validates without touching hardware and names what is wrong", "[config][daemon][process]") {
  graspd::testing::ScratchDirectory dir("check");
  auto run = [](const std::string& args, std::string& output) {
    const std::string command = std::string(GRASPD_EXECUTABLE) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    char buffer[512];
    output.clear();
    while (fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
    return WEXITSTATUS(pclose(pipe));
  };
  std::string out;
  // The default names endpoints where nothing listens: checking it connects to none of them.
  CHECK(run("--check-config " + configPath("graspd.yaml"), out) == 0);
  CHECK(out.find(": ok (hand ") != std::string::npos);
  const auto bad = variant(dir, "plugin: pa10", "plugin: pa11");
  CHECK(run("--check-config " + bad, out) == 1);
  CHECK(out.find("drivers.arm (pa11): driver plugin 'pa11'") != std::string::npos);
  const auto unknown_parameter = variant(dir, "stale_after_ms: 100,", "stale_after_ms: 100, speed: 3,");
  CHECK(run("--check-config " + unknown_parameter, out) == 1);
  CHECK(out.find("drivers.arm (pa10): parameter") != std::string::npos);
  CHECK(out.find("speed") != std::string::npos);
  CHECK(run("--config", out) == 2);
  CHECK(out.find("graspd: --config: 1 required TEXT missing") != std::string::npos);
  CHECK(run("", out) == 2);
  CHECK(out.find("give --config FILE or --check-config FILE") != std::string::npos);
  CHECK(run("--help", out) == 0);
  CHECK(out.find("--exit-after-goal") != std::string::npos);
}

TEST_CASE("docs/faults.md's table of the hardware file's fault bounds is what config/graspd.yaml holds", "[config][daemon]") {
  // One source of truth: the doc's rows `| `key` | value |` read as text, the file through the reader.
  std::ifstream doc(std::string(GRASPD_SOURCE_DIR) + "/docs/faults.md");
  std::string line;
  bool in_table = false;
  std::map<std::string, std::string> rows;
  while (std::getline(doc, line)) {
    if (line.rfind("## The hardware file's fault bounds", 0) == 0) in_table = true;
    else if (line.rfind("## ", 0) == 0) in_table = false;
    if (!in_table || line.rfind("| `", 0) != 0) continue;
    const auto key_end = line.find('`', 3);
    const auto value_start = line.find("| ", key_end) + 2;
    rows[line.substr(3, key_end - 3)] = line.substr(value_start, line.find(" |", value_start) - value_start);
  }
  REQUIRE(rows.size() == 6);
  const auto c = loadDaemonConfig(configPath("graspd.yaml"));
  auto parameter = [](const graspd::config::DriverChoice& d, const std::string& key) {
    for (const auto& [k, v] : d.parameters)
      if (k == key) return v;
    return std::string("(absent)");
  };
  CHECK(rows.at("drivers.hand.parameters.stale_after_ms") == parameter(c.hand_driver, "stale_after_ms"));
  CHECK(rows.at("drivers.arm.parameters.stale_after_ms") == parameter(c.arm_driver, "stale_after_ms"));
  CHECK(rows.at("drivers.tactile.parameters.stale_after_ms") == parameter(c.tactile_driver, "stale_after_ms"));
  CHECK(std::stod(rows.at("loop.overrun_budget")) == c.loop.overrun_budget);
  CHECK(std::stod(rows.at("loop.overrun_drain")) == c.loop.overrun_drain);
  CHECK(rows.at("loop.realtime") == (c.loop.realtime == graspd::config::RealtimeRequirement::Require ? "require" : "warn"));
}

TEST_CASE("The simulation's values in a hardware file are named by graspd --check-config, not those in the simulation's own file", "[config][daemon]") {
  const graspd::testing::ScratchDirectory dir("check-sim");
  const auto hardware = loadDaemonConfig(configPath("graspd.yaml"));
  CHECK(graspd::config::simulationValuesIn(hardware).empty());
  const auto sim = loadDaemonConfig(configPath("sim/graspd.yaml"));
  CHECK(sim.world == graspd::config::WorldKind::Simulation);
  CHECK(graspd::config::simulationValuesIn(sim).empty());
  // The simulation's values put into the hardware file, one after the other: each named by its key.
  const auto tmp_socket = variant(dir, "endpoint: \"can0\"", "endpoint: \"unix:/tmp/graspd-mock-hand.sock\"");
  const auto w1 = graspd::config::simulationValuesIn(loadDaemonConfig(tmp_socket));
  REQUIRE(w1.size() == 1);
  CHECK_THAT(w1[0], Catch::StartsWith("drivers.hand.parameters.endpoint: ") && Catch::Contains("/tmp"));
  const auto warn = variant(dir, "realtime: require ", "realtime: warn ");
  const auto w2 = graspd::config::simulationValuesIn(loadDaemonConfig(warn));
  REQUIRE(w2.size() == 1);
  CHECK_THAT(w2[0], Catch::StartsWith("loop.realtime: "));
  const auto bucket = variant(dir, "overrun_budget: 100", "overrun_budget: 2000");
  const auto w3 = graspd::config::simulationValuesIn(loadDaemonConfig(bucket));
  REQUIRE(w3.size() == 1);
  CHECK_THAT(w3[0], Catch::StartsWith("loop.overrun_budget"));
  // An I/O thread at or above the loop's priority is refused, naming the key.
  const auto io = variant(dir, "fingers: 5, io_priority: 70", "fingers: 5, io_priority: 80");
  CHECK_THROWS_WITH(loadDaemonConfig(io), Catch::Contains("drivers.hand.parameters.io_priority: expected 0") &&
                                              Catch::Contains("below loop.priority"));
}
