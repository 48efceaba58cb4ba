// InvalidInput: the one error type planner_online and planner throw for bad input or bad
// configuration.
//
// Every message names the offending field (a JSON-like path such as "contacts[2].normal")
// and what was expected, so a front end can print it as-is on one line. Both libraries throw
// only from validation and construction (the lifecycle side), never from inside a numerical
// routine or a per-cycle call.
#pragma once

#include <stdexcept>
#include <string>

namespace graspd::online {

class InvalidInput : public std::invalid_argument {
 public:
  InvalidInput(std::string field, const std::string& expectation)
      : std::invalid_argument(field + ": " + expectation), field_(std::move(field)) {}

  // The path of the field that failed, e.g. "friction" or "contacts[1].position".
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace graspd::online
