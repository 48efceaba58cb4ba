// Reading graspd documents (hand models, plan requests, scenarios) from YAML or JSON files into
// one tree type, so every reader of json_fields.hpp serves both formats with the same field
// names and the same error messages.
//
// The format follows the file name: ".yaml"/".yml" is YAML 1.2 (through yaml-cpp), anything
// else JSON. YAML plain scalars become numbers, booleans or null where they read as such
// (42, 4.5e-3, true, null, ~), quoted scalars stay strings; anchors and aliases are resolved.
#pragma once

#include <string>

#include "config/json_fields.hpp"

namespace graspd::config {

// Throws online::InvalidInput naming the file (and the line for YAML) on any read or syntax
// error.
Json readDocumentFile(const std::string& path);

// `source` names the text in error messages.
Json parseYaml(const std::string& text, const std::string& source);
Json parseJson(const std::string& text, const std::string& source);

}  // namespace graspd::config
