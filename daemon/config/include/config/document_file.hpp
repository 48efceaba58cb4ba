// Reading graspd documents (hand models, plan requests, scenarios) from YAML or JSON files into
// one tree type, so every reader of json_fields.hpp serves both formats with the same field
// names and the same error messages.
//
// The format follows the file name: ".yaml"/".yml" is YAML 1.2 (through yaml-cpp), anything
// else JSON. YAML plain scalars become numbers, booleans or null where they read as such
// (42, 4.5e-3, true, null, ~), quoted scalars stay strings; anchors and aliases are resolved.
#pragma once

#include <map>
#include <string>

#include "config/json_fields.hpp"

namespace graspd::config {

// Where each field of a YAML document is written: field path as json_fields.hpp names fields
// ("loop.rate_hz", "objects[0].shape") → 1-based line. Lets a reader say "file:line: key".
using SourceLines = std::map<std::string, int>;

// Throws online::InvalidInput naming the file (and the line for YAML) on any read or syntax
// error. `lines`, when given, receives every field's line (YAML only).
Json readDocumentFile(const std::string& path, SourceLines* lines = nullptr);

// `source` names the text in error messages.
Json parseYaml(const std::string& text, const std::string& source, SourceLines* lines = nullptr);
Json parseJson(const std::string& text, const std::string& source);

}  // namespace graspd::config
