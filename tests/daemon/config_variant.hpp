// Variants of config/graspd.yaml for the configuration tests: the default file with one piece
// of text replaced, written to a scratch folder, and the error loading it gives.
#pragma once

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "config/daemon_config.hpp"
#include "scratch_directory.hpp"
#include "support/config_paths.hpp"

namespace graspd::testing::config_variant {

using graspd::config::ConfigError;
using graspd::config::loadDaemonConfig;
using graspd::testing::configPath;

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The default config with `from` replaced by `to`, written next to it (so its relative paths
// still resolve); returns the path. The line of the replacement is where `from` was.
inline std::string variant(const graspd::testing::ScratchDirectory& dir, const std::string& from, const std::string& to) {
  std::string text = readText(configPath("graspd.yaml"));
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  const std::string hand = "hand: hands/";  // the variant lives elsewhere: name the hand absolutely
  if (const auto h = text.find(hand); h != std::string::npos) text.replace(h, hand.size(), "hand: " + configPath("hands/"));
  const std::string path = dir.file("graspd.yaml");
  std::ofstream(path) << text;
  return path;
}

inline int lineOf(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return -1;
}

inline ConfigError errorOf(const std::string& path) {
  try {
    (void)loadDaemonConfig(path);
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("the configuration was accepted");
  return ConfigError("", 0, "", "");
}

}  // namespace graspd::testing::config_variant
