// The seed scenario's request text (config/scenarios/seed_cylinder.yaml) with one piece
// replaced, for the tests that feed a request one bad field at a time.
#pragma once

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "support/config_paths.hpp"

namespace graspd::testing {

inline std::string seedScenarioWith(const std::string& replace, const std::string& by) {
  std::ifstream in(configPath("scenarios/seed_cylinder.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find(replace);
  REQUIRE(at != std::string::npos);
  s.replace(at, replace.size(), by);
  return s;
}

}  // namespace graspd::testing
