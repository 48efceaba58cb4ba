// graspd's three drivers through their lifecycle; see device_set.hpp.
#include "service/device_set.hpp"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace graspd::service {

namespace {

loader::DriverHandle makeDriver(const config::DriverChoice& choice, const char* kind,
                                const std::vector<std::string>& dirs, std::vector<std::string>& paths) {
  const std::string field = std::string("drivers.") + kind;
  try {
    const loader::DriverPlugin plugin = loader::DriverPlugin::load(choice.plugin, dirs);
    paths.push_back(plugin.path());
    loader::DriverHandle driver = plugin.create(kind);
    drivers::DriverParameters parameters;
    for (const auto& [key, value] : choice.parameters) parameters.set(key, value);
    const drivers::LifecycleResult r = driver->configure(parameters);
    if (!r.ok) throw std::runtime_error(r.message);
    return driver;
  } catch (const std::exception& e) {
    throw std::runtime_error(field + " (" + choice.plugin + "): " + e.what());
  }
}

}  // namespace

std::vector<std::string> pluginSearchPath(const config::DaemonConfig& config) {
  std::vector<std::string> dirs = config.plugin_directories;
  for (std::string& d : loader::defaultPluginDirectories()) dirs.push_back(std::move(d));
  return dirs;
}

DeviceSet::DeviceSet(const config::DaemonConfig& config, const std::vector<std::string>& dirs)
    : hand_(makeDriver(config.hand_driver, "hand", dirs, plugin_paths_)),
      arm_(makeDriver(config.arm_driver, "arm", dirs, plugin_paths_)),
      tactile_(makeDriver(config.tactile_driver, "tactile", dirs, plugin_paths_)) {
  hand_driver_ = dynamic_cast<drivers::HandDriver*>(hand_.get());
  arm_driver_ = dynamic_cast<drivers::ArmDriver*>(arm_.get());
  tactile_driver_ = dynamic_cast<drivers::TactileDriver*>(tactile_.get());
  if (hand_driver_ == nullptr || arm_driver_ == nullptr || tactile_driver_ == nullptr)
    throw std::runtime_error("drivers: a plugin returned a driver of the wrong kind");
  if (hand_driver_->jointCount() != config.hand.model.jointCount())
    throw std::runtime_error("drivers.hand (" + config.hand_driver.plugin + "): the driver has " +
                             std::to_string(hand_driver_->jointCount()) + " joints, the hand model " +
                             std::to_string(config.hand.model.jointCount()));
}

DeviceSet::~DeviceSet() { shutdown(); }

std::string DeviceSet::activate() {
  std::vector<drivers::Driver*> done;
  activation_notes_.clear();
  for (auto [driver, name] : {std::pair<drivers::Driver*, const char*>{hand_.get(), "hand"},
                              {arm_.get(), "arm"}, {tactile_.get(), "tactile"}}) {
    const drivers::LifecycleResult r = driver->activate();
    if (!r.ok) {
      for (drivers::Driver* d : done) (void)d->deactivate();
      return std::string("drivers.") + name + ": " + r.message;
    }
    done.push_back(driver);
    if (!r.message.empty()) activation_notes_.push_back(std::string("drivers.") + name + ": " + r.message);
  }
  return "";
}

std::string DeviceSet::recover(drivers::DeviceKind kind) {
  drivers::Driver* d = kind == drivers::DeviceKind::Hand ? hand_.get()
                       : kind == drivers::DeviceKind::Arm ? arm_.get()
                                                          : tactile_.get();
  const std::string name = std::string("drivers.") + drivers::toString(kind);
  if (d->state() != drivers::LifecycleState::Fault) {
    const drivers::LifecycleResult f = d->enterFault("reset by the operator");
    if (!f.ok) return name + ": " + f.message;
  }
  const drivers::LifecycleResult r = d->recover();
  if (!r.ok) return name + ": " + r.message;
  const drivers::LifecycleResult a = d->activate();
  return a.ok ? "" : name + ": " + a.message;
}

void DeviceSet::shutdown() {
  for (drivers::Driver* d : {tactile_.get(), arm_.get(), hand_.get()})
    if (d != nullptr) (void)d->shutdown();
}

std::vector<std::pair<std::string, drivers::DriverDiagnostics>> DeviceSet::diagnostics() const {
  return {{"hand", hand_->diagnostics()}, {"arm", arm_->diagnostics()}, {"tactile", tactile_->diagnostics()}};
}

}  // namespace graspd::service
