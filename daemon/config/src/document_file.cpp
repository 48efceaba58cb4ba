// YAML and JSON documents into one tree; see document_file.hpp.
#include "config/document_file.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "planner_online/invalid_input.hpp"

namespace graspd::config {

using online::InvalidInput;

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// YAML 1.2 core-schema resolution of a plain scalar.
Json plainScalar(const std::string& s) {
  if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  long long integer = 0;
  const char* end = s.data() + s.size();
  const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
  if (auto [ptr, ec] = std::from_chars(begin, end, integer); ec == std::errc() && ptr == end)
    return integer;
  double real = 0.0;
  if (auto [ptr, ec] = std::from_chars(begin, end, real); ec == std::errc() && ptr == end)
    return real;
  if (s == ".inf" || s == "+.inf") return std::numeric_limits<double>::infinity();
  if (s == "-.inf") return -std::numeric_limits<double>::infinity();
  return s;
}

// `path` is the node's field path (fieldPath / "[i]" as json_fields.hpp names fields); every
// node's line goes into `lines` when it is given.
Json toJson(const YAML::Node& node, const std::string& source, const std::string& path,
            SourceLines* lines) {
  if (lines != nullptr && !path.empty()) lines->emplace(path, node.Mark().line + 1);
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar:
      // A quoted scalar carries the non-specific tag "!": it is a string whatever it reads as.
      return node.Tag() == "!" ? Json(node.Scalar()) : plainScalar(node.Scalar());
    case YAML::NodeType::Sequence: {
      Json array = Json::array();
      for (const YAML::Node& item : node)
        array.push_back(
            toJson(item, source, path + "[" + std::to_string(array.size()) + "]", lines));
      return array;
    }
    case YAML::NodeType::Map: {
      Json object = Json::object();
      for (const auto& entry : node) {
        if (!entry.first.IsScalar())
          throw InvalidInput(source, "line " + std::to_string(entry.first.Mark().line + 1) +
                                         ": mapping keys must be plain names");
        const std::string key = entry.first.Scalar();
        if (object.contains(key))
          throw InvalidInput(source, "line " + std::to_string(entry.first.Mark().line + 1) +
                                         ": duplicate key \"" + key + "\"");
        const std::string child = fieldPath(path, key);
        // A key's line is where the key is written (its value may start on the next line).
        if (lines != nullptr) lines->emplace(child, entry.first.Mark().line + 1);
        object[key] = toJson(entry.second, source, child, lines);
      }
      return object;
    }
  }
  return nullptr;
}

}  // namespace

Json parseYaml(const std::string& text, const std::string& source, SourceLines* lines) {
  try {
    return toJson(YAML::Load(text), source, "", lines);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(
        source, "not valid YAML (line " + std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
  }
}

Json parseJson(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    throw InvalidInput(source, std::string("not valid JSON (") + e.what() + ")");
  }
}

Json readDocumentFile(const std::string& path, SourceLines* lines) {
  std::ifstream file(path);
  if (!file) throw InvalidInput(path, "cannot open file");
  std::ostringstream text;
  text << file.rdbuf();
  if (endsWith(path, ".yaml") || endsWith(path, ".yml")) return parseYaml(text.str(), path, lines);
  return parseJson(text.str(), path);
}

}  // namespace graspd::config
