// The driver plugin ABI: what a shared library must export to be loaded by graspd
// (drivers/loader/plugin_loader.hpp). Bump kDriverAbiVersion whenever a class in drivers/ changes
// layout or virtual functions; graspd refuses a plugin built for another version.
//
//   extern "C" int graspd_driver_abi_version();            // returns kDriverAbiVersion
//   extern "C" graspd::drivers::Driver* graspd_create_driver(const char* kind, int abi_version);
//       // kind "hand", "arm" or "tactile"; nullptr when the plugin has no such driver or the
//       // version differs
//   extern "C" void graspd_destroy_driver(graspd::drivers::Driver* driver);
//
// GRASPD_DRIVER_PLUGIN(factory) defines all three around a factory
// `std::unique_ptr<Driver> factory(std::string_view kind)`.
#pragma once

#include <memory>
#include <string_view>

#include "drivers/driver.hpp"

namespace graspd::drivers {
inline constexpr int kDriverAbiVersion = 2;  // 2: DriverDiagnostics gained reconnects, sample times, decode_errors
}

#define GRASPD_DRIVER_PLUGIN(factory)                                                              \
  extern "C" __attribute__((visibility("default"))) int graspd_driver_abi_version() {              \
    return ::graspd::drivers::kDriverAbiVersion;                                                   \
  }                                                                                                \
  extern "C" __attribute__((visibility("default")))::graspd::drivers::Driver* graspd_create_driver( \
      const char* kind, int abi_version) {                                                         \
    if (abi_version != ::graspd::drivers::kDriverAbiVersion || kind == nullptr) return nullptr;    \
    try {                                                                                          \
      return factory(std::string_view(kind)).release();                                            \
    } catch (...) {                                                                                \
      return nullptr;                                                                              \
    }                                                                                              \
  }                                                                                                \
  extern "C" __attribute__((visibility("default"))) void graspd_destroy_driver(                    \
      ::graspd::drivers::Driver* driver) {                                                         \
    delete driver;                                                                                 \
  }
