// Loading driver plugins (drivers/interface/include/drivers/plugin_abi.hpp): dlopen a shared
// library by name or path, check its ABI version, create its drivers. A lifecycle call of the
// supervisor at start-up: it throws PluginError with a message naming the plugin (a wrong path,
// a missing symbol, a version mismatch, a kind the plugin lacks) before any hardware moves.
//
// Names: "dlr_hit2" is looked up as libgraspd_driver_dlr_hit2.so in each search directory in
// turn; anything containing '/' is a path. A loaded library stays loaded while any driver it
// made is alive (each driver's deleter holds the library).
//
// A plugin runs as graspd: a directory searched (or holding a plugin given by path) and the
// plugin file must be owned by root or by graspd's own user and not writable by every user, or
// the load is refused naming it. No directory is compiled into the binary: the defaults are
// found from the running executable (defaultPluginDirectories).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/driver.hpp"

namespace graspd::loader {

class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LoadedLibrary;  // the dlopen handle

struct DriverDeleter {
  std::shared_ptr<LoadedLibrary> library;
  void operator()(drivers::Driver* driver) const noexcept;
};
using DriverHandle = std::unique_ptr<drivers::Driver, DriverDeleter>;

class DriverPlugin {
 public:
  // Finds and opens the plugin; throws PluginError.
  static DriverPlugin load(const std::string& name_or_path, const std::vector<std::string>& search_dirs);

  const std::string& path() const { return path_; }
  // A new driver of the kind ("hand", "arm", "tactile"); throws PluginError when the plugin has
  // none.
  DriverHandle create(const std::string& kind) const;

 private:
  std::string path_;
  std::shared_ptr<LoadedLibrary> library_;
};

// The plugins of this executable, those that exist: the install prefix's
// (<prefix>/lib/graspd/plugins, the executable in <prefix>/bin), then, for an executable in a
// build tree, that tree's plugins/ (its root: the nearest folder holding CMakeCache.txt, at most
// kBuildTreeDepth folders up from the executable's).
std::vector<std::string> defaultPluginDirectories();
inline constexpr int kBuildTreeDepth = 4;  // daemon/service/graspd, tests/<library>/<test>: 3

// Empty when the directory or file may hold a plugin; otherwise why not (owner, mode).
std::string untrustedBecause(const std::string& path);

}  // namespace graspd::loader
