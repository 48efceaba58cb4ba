// InvalidInput: the one error type planner_core throws for bad user input.
//
// Every message names the offending field (a JSON-like path such as "contacts[2].normal")
// and what was expected, so a front end can print it as-is on one line. planner_core throws
// only from validation, never from inside a numerical routine.
#pragma once

#include <stdexcept>
#include <string>

namespace graspd::planner {

class InvalidInput : public std::invalid_argument {
 public:
  InvalidInput(std::string field, const std::string& expectation)
      : std::invalid_argument(field + ": " + expectation), field_(std::move(field)) {}

  // The path of the field that failed, e.g. "friction" or "contacts[1].position".
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

}  // namespace graspd::planner
