// DDS Security in graspd's configuration (docs/configuration.md, `dds`): a network interface
// without security is refused naming dds.security unless dds.allow_insecure_network says so; a
// role's folder of scripts/make_dds_pki.sh loads, relative to the file; each file missing, of
// the wrong kind or readable by every user is refused by its key; graspd --check-config says
// the same; graspd --ip-address-allow writes the systemd sandbox's drop-in of a configuration.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "config_variant.hpp"

using namespace graspd::testing::config_variant;

namespace {

const std::string kDds = "dds: {domain: 0, interfaces: [], status_rate_hz: 100, object_pose_max_age: 1.0}";

// The default file with this dds line, at dir/graspd.yaml (each call overwrites the last).
std::string withDds(const graspd::testing::ScratchDirectory& dir, const std::string& dds) { return variant(dir, kDds, dds); }

// graspd with these arguments: its output (stdout and stderr) and exit status.
std::string runGraspd(const std::string& args, int& status) {
  const std::string command = std::string(GRASPD_EXECUTABLE) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string output;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  status = WEXITSTATUS(pclose(pipe));
  return output;
}

std::string checkConfig(const std::string& path, int& status) { return runGraspd("--check-config " + path, status); }

}  // namespace

TEST_CASE("A network interface without DDS Security is refused naming dds.security, unless dds.allow_insecure_network says so", "[config][daemon]") {
  graspd::testing::ScratchDirectory dir("dds-config");
  const std::string open = withDds(dir, "dds: {domain: 0, interfaces: [eth0], status_rate_hz: 100}");
  const ConfigError e = errorOf(open);
  CHECK(e.key() == "dds.security");
  CHECK(e.line() == lineOf(open, "interfaces: [eth0]"));
  CHECK_THAT(e.what(), Catch::Contains("required when dds.interfaces names a network interface ('eth0')") &&
                           Catch::Contains("dds.allow_insecure_network: true"));
  int status = 0;
  const std::string said = checkConfig(open, status);
  CHECK(status == 1);
  CHECK_THAT(said, Catch::Contains("dds.security: required when dds.interfaces"));

  const auto c = loadDaemonConfig(withDds(dir, "dds: {domain: 0, interfaces: [eth0], status_rate_hz: 100, allow_insecure_network: true}"));
  CHECK(c.dds.interfaces == std::vector<std::string>{"eth0"});
  CHECK(c.dds.allow_insecure_network);
  CHECK_FALSE(c.dds.security.enabled());
  // Loopback and shared memory only: no security needed (the default file).
  CHECK_FALSE(loadDaemonConfig(configPath("graspd.yaml")).dds.security.enabled());
  const ConfigError typo = errorOf(withDds(dir, "dds: {domain: 0, interfaces: [eth0], allow_insecure_network: yes please}"));
  CHECK(typo.key() == "dds.allow_insecure_network");
}

TEST_CASE("dds.security takes a role's folder of make_dds_pki.sh and refuses each unfit file by its key", "[config][daemon]") {
  graspd::testing::ScratchDirectory dir("dds-config");
  const std::string make = "bash " GRASPD_SOURCE_DIR "/scripts/make_dds_pki.sh " + dir.file("keys") + " > " + dir.file("pki.log") + " 2>&1";
  REQUIRE(std::system(make.c_str()) == 0);
  const std::string graspd = dir.file("keys/graspd");

  // Relative to the configuration's folder, on a network interface: loads, every path absolute.
  const std::string secured = withDds(dir, "dds: {domain: 0, interfaces: [eth0], security: {directory: keys/graspd}}");
  const auto c = loadDaemonConfig(secured);
  REQUIRE(c.dds.security.enabled());
  CHECK(c.dds.security.certificate == graspd + "/cert.pem");
  CHECK(c.dds.security.private_key == graspd + "/key.pem");
  CHECK(c.dds.security.identity_ca == graspd + "/identity_ca.pem");
  CHECK(c.dds.security.permissions_ca == graspd + "/permissions_ca.pem");
  CHECK(c.dds.security.governance == graspd + "/governance.p7s");
  CHECK(c.dds.security.permissions == graspd + "/permissions.p7s");
  int status = 0;
  const std::string said = checkConfig(secured, status);
  CHECK(status == 0);
  CHECK_THAT(said, Catch::Contains(": ok (hand "));

  struct Case {
    const char* what;
    std::string security;
    const char* key;
    const char* says;
  };
  const std::vector<Case> refused{
      {"a document that is a certificate", "{directory: keys/graspd, governance: keys/graspd/cert.pem}", "dds.security.governance",
       "is not an S/MIME signed document"},
      {"a key that is a certificate", "{directory: keys/graspd, private_key: keys/graspd/cert.pem}", "dds.security.private_key",
       "is not a PEM private key"},
      {"a file that is not there", "{directory: keys/graspd, permissions: keys/none.p7s}", "dds.security.permissions", "no file"},
      {"a folder without the files", "{directory: keys}", "dds.security.identity_ca", "no file"},
      {"no certificate", "{governance: keys/graspd/governance.p7s}", "dds.security.certificate", "required"},
      {"a misspelt key", "{directory: keys/graspd, certficate: keys/graspd/cert.pem}", "dds.security.certficate", "unknown key"},
  };
  for (const Case& k : refused) {
    INFO(k.what);
    const ConfigError e = errorOf(withDds(dir, "dds: {domain: 0, interfaces: [], security: " + k.security + "}"));
    CHECK(e.key() == k.key);
    CHECK_THAT(e.what(), Catch::Contains(k.says));
  }
  // A private key every user may read: whoever reads it may act as graspd.
  REQUIRE(::chmod((graspd + "/key.pem").c_str(), 0644) == 0);
  const ConfigError exposed = errorOf(withDds(dir, "dds: {domain: 0, interfaces: [eth0], security: {directory: keys/graspd}}"));
  CHECK(exposed.key() == "dds.security.private_key");
  CHECK_THAT(exposed.what(), Catch::Contains("may be read by every user"));
  REQUIRE(::chmod((graspd + "/key.pem").c_str(), 0640) == 0);  // graspd's group may: loads
  CHECK(loadDaemonConfig(dir.file("graspd.yaml")).dds.security.enabled());
}

TEST_CASE("graspd --ip-address-allow writes the sandbox's drop-in: the drivers' IPv4 endpoints, each DDS interface's network and the discovery group", "[config][daemon]") {
  graspd::testing::ScratchDirectory dir("dds-config");
  // The hardware file: the PA10 and the Tekscan bridge at 192.0.2.10 and .11, the hand on can0.
  int status = 0;
  const std::string hardware = runGraspd("--ip-address-allow " + configPath("graspd.yaml"), status);
  CHECK(status == 0);
  CHECK_THAT(hardware, Catch::Contains("[Service]\nIPAddressAllow=localhost\n# drivers.arm endpoint\nIPAddressAllow=192.0.2.10\n"
                                       "# drivers.tactile endpoint\nIPAddressAllow=192.0.2.11\n"));
  CHECK_THAT(hardware, !Catch::Contains("can0") && !Catch::Contains("239.255.0.1"));
  // On the loopback interface (its address 127.0.0.1, netmask 255.0.0.0): 127.0.0.0/8 and the
  // multicast group of DDS discovery.
  const std::string lo = runGraspd(
      "--ip-address-allow " + withDds(dir, "dds: {domain: 0, interfaces: [lo], allow_insecure_network: true}"), status);
  CHECK(status == 0);
  CHECK_THAT(lo, Catch::Contains("# dds.interfaces lo\nIPAddressAllow=127.0.0.0/8\n# DDS discovery multicast\nIPAddressAllow=239.255.0.1\n"));
  // Every value line is one systemd reads as an address: no comment after a value.
  std::istringstream lines(lo);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("IPAddressAllow=", 0) == 0) CHECK(line.find(' ') == std::string::npos);
}
