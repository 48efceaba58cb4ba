// dlopen-based driver plugins with an ABI check (see the header).
#include "loader/plugin_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include "drivers/plugin_abi.hpp"

namespace graspd::loader {

class LoadedLibrary {
 public:
  explicit LoadedLibrary(void* handle) : handle_(handle) {}
  ~LoadedLibrary() { dlclose(handle_); }
  LoadedLibrary(const LoadedLibrary&) = delete;
  LoadedLibrary& operator=(const LoadedLibrary&) = delete;
  void* symbol(const char* name) const { return dlsym(handle_, name); }

 private:
  void* handle_;
};

namespace {

using AbiVersionFn = int (*)();
using CreateFn = drivers::Driver* (*)(const char*, int);
using DestroyFn = void (*)(drivers::Driver*);

std::string resolvePath(const std::string& name, const std::vector<std::string>& dirs) {
  if (name.find('/') != std::string::npos) return name;
  const std::string file = "libgraspd_driver_" + name + ".so";
  std::string tried;
  for (const auto& dir : dirs) {
    const std::string candidate = dir + "/" + file;
    if (access(candidate.c_str(), R_OK) == 0) return candidate;
    tried += (tried.empty() ? "" : ", ") + candidate;
  }
  throw PluginError("driver plugin '" + name + "': no " + file + " in the plugin directories (" +
                    (tried.empty() ? std::string("none given") : tried) + ")");
}

}  // namespace

void DriverDeleter::operator()(drivers::Driver* driver) const noexcept {
  if (driver == nullptr) return;
  auto destroy = reinterpret_cast<DestroyFn>(library->symbol("graspd_destroy_driver"));
  destroy(driver);
}

DriverPlugin DriverPlugin::load(const std::string& name_or_path, const std::vector<std::string>& search_dirs) {
  DriverPlugin plugin;
  plugin.path_ = resolvePath(name_or_path, search_dirs);
  void* handle = dlopen(plugin.path_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw PluginError("driver plugin '" + plugin.path_ + "': " + dlerror());
  plugin.library_ = std::make_shared<LoadedLibrary>(handle);
  for (const char* name : {"graspd_driver_abi_version", "graspd_create_driver", "graspd_destroy_driver"})
    if (plugin.library_->symbol(name) == nullptr)
      throw PluginError("driver plugin '" + plugin.path_ + "': missing symbol " + name +
                        " (is it a graspd driver plugin? see drivers/plugin_abi.hpp)");
  const int version = reinterpret_cast<AbiVersionFn>(plugin.library_->symbol("graspd_driver_abi_version"))();
  if (version != drivers::kDriverAbiVersion)
    throw PluginError("driver plugin '" + plugin.path_ + "': built for driver ABI " + std::to_string(version) +
                      ", this graspd uses " + std::to_string(drivers::kDriverAbiVersion) + "; rebuild the plugin");
  return plugin;
}

DriverHandle DriverPlugin::create(const std::string& kind) const {
  auto create_fn = reinterpret_cast<CreateFn>(library_->symbol("graspd_create_driver"));
  drivers::Driver* driver = create_fn(kind.c_str(), drivers::kDriverAbiVersion);
  if (driver == nullptr) throw PluginError("driver plugin '" + path_ + "': has no driver of kind '" + kind + "'");
  return DriverHandle(driver, DriverDeleter{library_});
}

std::string defaultPluginDirectory() { return GRASPD_PLUGIN_DIR; }

}  // namespace graspd::loader
