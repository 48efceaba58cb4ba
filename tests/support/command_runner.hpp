// Runs a graspctl subcommand function (istream, ostream, ostream) → exit code on a document
// and keeps what it wrote, for the front-end tests.
#pragma once

#include <sstream>
#include <string>

#include "config/json_fields.hpp"

namespace graspd::testing {

struct CommandRun {
  int code = 0;
  config::Json output;  // parsed standard output when code == 0
  std::string error;    // standard error
};

template <class Command>
CommandRun runOnDocument(Command command, const std::string& document) {
  std::istringstream in(document);
  std::ostringstream out, err;
  CommandRun run;
  run.code = command(in, out, err);
  run.error = err.str();
  if (run.code == 0) run.output = config::Json::parse(out.str());
  return run;
}

}  // namespace graspd::testing
