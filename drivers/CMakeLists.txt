# drivers/: the driver interface (header-only, installed with a CMake package so a site can build
# a plugin outside this repository), the wire formats, the socket transport, the plugin loader,
# and one plugin per device. Depends on rt/ only (and zlib for the CRC).
set(GRASPD_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)

add_library(graspd_driver_interface INTERFACE)
add_library(graspd::driver_interface ALIAS graspd_driver_interface)
target_include_directories(graspd_driver_interface INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/interface/include> $<INSTALL_INTERFACE:include>)
target_compile_features(graspd_driver_interface INTERFACE cxx_std_20)

add_subdirectory(wire)
add_subdirectory(transport)
add_subdirectory(loader)

# graspd_driver_plugin(name sources…): libgraspd_driver_<name>.so in ${GRASPD_PLUGIN_OUTPUT_DIR};
# only the three extern "C" symbols of plugin_abi.hpp are exported.
function(graspd_driver_plugin name)
  add_library(graspd_driver_${name} MODULE ${ARGN})
  target_link_libraries(graspd_driver_${name} PRIVATE graspd::driver_interface graspd::wire graspd::transport)
  set_target_properties(graspd_driver_${name} PROPERTIES
    PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${GRASPD_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  install(TARGETS graspd_driver_${name} LIBRARY DESTINATION lib/graspd/plugins)
endfunction()
graspd_driver_plugin(dlr_hit2 dlr_hit2/dlr_hit2_driver.cpp)
graspd_driver_plugin(pa10 pa10/pa10_driver.cpp)
graspd_driver_plugin(tekscan tekscan/tekscan_driver.cpp)

# The package: find_package(graspdDrivers) gives graspd::driver_interface and graspd::rt.
include(CMakePackageConfigHelpers)
set_target_properties(graspd_driver_interface PROPERTIES EXPORT_NAME driver_interface)
set_target_properties(graspd_rt PROPERTIES EXPORT_NAME rt)
install(TARGETS graspd_driver_interface graspd_rt EXPORT graspdDriversTargets
        ARCHIVE DESTINATION lib INCLUDES DESTINATION include)
install(DIRECTORY interface/include/drivers ${PROJECT_SOURCE_DIR}/rt/include/rt DESTINATION include)
install(EXPORT graspdDriversTargets NAMESPACE graspd:: DESTINATION lib/cmake/graspdDrivers)
configure_package_config_file(graspdDriversConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/graspdDriversConfig.cmake INSTALL_DESTINATION lib/cmake/graspdDrivers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/graspdDriversConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/graspdDriversConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/graspdDriversConfigVersion.cmake
        DESTINATION lib/cmake/graspdDrivers)
