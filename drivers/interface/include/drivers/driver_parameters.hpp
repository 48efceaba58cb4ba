// DriverParameters: a driver's configuration as the daemon hands it over — flat key → text
// pairs (the config file's `drivers.<name>.parameters`, values as written). The typed getters
// throw ParameterError naming the key and the expectation; configure() turns that into its
// LifecycleResult. Lifecycle side only (allocates).
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace graspd::drivers {

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DriverParameters {
 public:
  DriverParameters() = default;
  DriverParameters(std::initializer_list<std::pair<const std::string, std::string>> values) : values_(values) {}

  void set(const std::string& key, const std::string& value) { values_[key] = value; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::map<std::string, std::string>& values() const { return values_; }

  std::string text(const std::string& key, const std::string& fallback) const {
    used_.insert(key);
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
  }
  std::string requiredText(const std::string& key) const {
    used_.insert(key);
    const auto it = values_.find(key);
    if (it == values_.end() || it->second.empty()) throw ParameterError(key + ": required, not given");
    return it->second;
  }
  // A finite number in [min, max].
  double number(const std::string& key, double fallback, double min, double max) const {
    used_.insert(key);
    const auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || errno != 0 || !std::isfinite(value) ||
        value < min || value > max)
      throw ParameterError(key + ": expected a number in [" + trim(min) + ", " + trim(max) +
                           "], got '" + it->second + "'");
    return value;
  }
  // An integer in [min, max] (decimal or 0x hex).
  long integer(const std::string& key, long fallback, long min, long max) const {
    used_.insert(key);
    const auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(it->second.c_str(), &end, 0);
    if (end == it->second.c_str() || *end != '\0' || errno != 0 || value < min || value > max)
      throw ParameterError(key + ": expected an integer in [" + std::to_string(min) + ", " +
                           std::to_string(max) + "], got '" + it->second + "'");
    return value;
  }
  // Throws for any key no getter asked for (a typo must not be silently ignored).
  void rejectUnused() const {
    for (const auto& [key, value] : values_)
      if (used_.count(key) == 0) throw ParameterError(key + ": unknown parameter for this driver");
  }

 private:
  static std::string trim(double v) {
    std::string s = std::to_string(v);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  std::map<std::string, std::string> values_;
  mutable std::set<std::string> used_;
};

}  // namespace graspd::drivers
