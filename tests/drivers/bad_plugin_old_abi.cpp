// A plugin built against an older driver ABI: exports the symbols, reports version 0.
// The C names are the plugin ABI's (drivers/plugin_abi.hpp), not graspd's naming convention.
namespace graspd::drivers { class Driver; }
extern "C" int graspd_driver_abi_version() { return 0; }  // NOLINT(readability-identifier-naming)
extern "C" graspd::drivers::Driver* graspd_create_driver(const char*, int) { return nullptr; }  // NOLINT(readability-identifier-naming)
extern "C" void graspd_destroy_driver(graspd::drivers::Driver*) {}  // NOLINT(readability-identifier-naming)
