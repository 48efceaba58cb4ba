// dlopen-based driver plugins with an ABI check (see the header).
#include "loader/plugin_loader.hpp"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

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

void requireTrusted(const std::string& name, const std::string& path, const char* what) {
  if (const std::string why = untrustedBecause(path); !why.empty())
    throw PluginError("driver plugin '" + name + "': " + what + " '" + path + "' " + why +
                      ": a library there would run as graspd (chown it to root, chmod o-w)");
}

std::string resolvePath(const std::string& name, const std::vector<std::string>& dirs) {
  if (name.find('/') != std::string::npos) {
    const std::filesystem::path p(name);
    if (std::filesystem::exists(p)) {
      requireTrusted(name, p.parent_path().empty() ? "." : p.parent_path().string(), "the directory");
      requireTrusted(name, name, "the file");
    }
    return name;
  }
  const std::string file = "libgraspd_driver_" + name + ".so";
  std::string tried;
  for (const auto& dir : dirs) {
    const std::string candidate = dir + "/" + file;
    if (access(candidate.c_str(), R_OK) == 0) {
      requireTrusted(name, dir, "the plugin directory");
      requireTrusted(name, candidate, "the file");
      return candidate;
    }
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

std::string untrustedBecause(const std::string& path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) return "cannot be examined";
  if ((st.st_mode & S_IWOTH) != 0) return "may be written by every user";
  if (st.st_uid != 0 && st.st_uid != ::geteuid())
    return "is owned by uid " + std::to_string(st.st_uid) + ", neither root nor graspd's user";
  return "";
}

std::vector<std::string> defaultPluginDirectories() {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return dirs;
  const fs::path installed = exe.parent_path().parent_path() / "lib" / "graspd" / "plugins";
  if (fs::is_directory(installed, ec)) dirs.push_back(installed.string());
  fs::path up = exe.parent_path();
  for (int level = 0; level < kBuildTreeDepth && up != up.root_path(); ++level, up = up.parent_path()) {
    if (!fs::exists(up / "CMakeCache.txt", ec)) continue;
    if (fs::is_directory(up / "plugins", ec)) dirs.push_back((up / "plugins").string());
    break;
  }
  return dirs;
}

}  // namespace graspd::loader
