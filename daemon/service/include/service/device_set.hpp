// DeviceSet: graspd's three drivers (hand, arm, tactile), loaded from their plugins by name
// (drivers/loader), configured with the config's parameters, and taken through their lifecycle
// together. Construction loads and configures only — it never touches hardware, so
// `graspd --check-config` builds one and throws it away. Lifecycle side: every call may block
// and throws or returns a message naming the driver ("drivers.tactile: …").
#pragma once

#include <string>
#include <vector>

#include "config/daemon_config.hpp"
#include "drivers/arm_driver.hpp"
#include "drivers/hand_driver.hpp"
#include "drivers/tactile_driver.hpp"
#include "loader/plugin_loader.hpp"

namespace graspd::service {

class DeviceSet {
 public:
  // Throws std::runtime_error naming the driver: a plugin that does not load, a kind it lacks,
  // a parameter it refuses, a hand whose joint count differs from the hand model's.
  DeviceSet(const config::DaemonConfig& config, const std::vector<std::string>& plugin_directories);
  ~DeviceSet();
  DeviceSet(const DeviceSet&) = delete;
  DeviceSet& operator=(const DeviceSet&) = delete;

  // "" when all three are active; otherwise the first failure (those activated are deactivated).
  std::string activate();
  // What each driver's activation said (its endpoint, its I/O thread's scheduling), for the log.
  const std::vector<std::string>& activationNotes() const { return activation_notes_; }
  // Clears a device fault latched in a driver (enterFault → recover → activate); "" on success.
  std::string recover(drivers::DeviceKind kind);
  void shutdown();

  drivers::HandDriver& hand() { return *hand_driver_; }
  drivers::ArmDriver& arm() { return *arm_driver_; }
  drivers::TactileDriver& tactile() { return *tactile_driver_; }
  std::vector<std::pair<std::string, drivers::DriverDiagnostics>> diagnostics() const;
  // The plugin files loaded: hand, arm, tactile.
  const std::vector<std::string>& pluginPaths() const { return plugin_paths_; }

 private:
  std::vector<std::string> plugin_paths_;  // before the handles: filled while they are made
  std::vector<std::string> activation_notes_;
  loader::DriverHandle hand_, arm_, tactile_;
  drivers::HandDriver* hand_driver_ = nullptr;
  drivers::ArmDriver* arm_driver_ = nullptr;
  drivers::TactileDriver* tactile_driver_ = nullptr;
};

// The plugin directories graspd searches: the config's, then the installed ones next to the
// executable (<prefix>/lib/graspd/plugins), then the build tree's.
std::vector<std::string> pluginSearchPath(const config::DaemonConfig& config);

}  // namespace graspd::service
