# Tests of the driver plugins: loading and lifecycle, and each driver against mock_world over
# real sockets on loopback.
add_library(test_plugin_no_symbols MODULE bad_plugin_no_symbols.cpp)
add_library(test_plugin_old_abi MODULE bad_plugin_old_abi.cpp)

graspd_test(test_drivers test_plugin_loading.cpp test_driver_integration.cpp test_device_link.cpp ../support/allocation_guard.cpp)
target_link_libraries(test_drivers PRIVATE graspd::driver_loader graspd::transport mock_world_lib)
target_compile_definitions(test_drivers PRIVATE
  TEST_PLUGIN_NO_SYMBOLS="$<TARGET_FILE:test_plugin_no_symbols>" TEST_PLUGIN_OLD_ABI="$<TARGET_FILE:test_plugin_old_abi>"
  GRASPD_EXECUTABLE="$<TARGET_FILE:graspd>" GRASPD_BUILD_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
target_include_directories(test_drivers PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(test_drivers graspd graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan
                 test_plugin_no_symbols test_plugin_old_abi)

add_executable(test_drivers_vcan test_driver_vcan.cpp)
target_link_libraries(test_drivers_vcan PRIVATE test_support graspd::driver_loader mock_world_lib)
add_dependencies(test_drivers_vcan graspd_driver_dlr_hit2)
catch_discover_tests(test_drivers_vcan TEST_PREFIX "test_drivers_vcan: "
                     PROPERTIES SKIP_REGULAR_EXPRESSION "vcan0 unavailable: skipped")

# The installed package: install this build into a scratch prefix, build the example plugin
# outside the tree against it, and load that plugin with graspd's loader.
add_executable(test_external_plugin test_external_plugin.cpp)
target_link_libraries(test_external_plugin PRIVATE graspd::driver_loader)
set(scratch ${CMAKE_BINARY_DIR}/external-plugin)
add_test(NAME "drivers: a plugin built outside the tree against the installed package loads and runs"
         COMMAND sh -c "rm -rf ${scratch} && ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${scratch}/prefix > ${scratch}.install.log && \
${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/external_plugin -B ${scratch}/build -DCMAKE_PREFIX_PATH=${scratch}/prefix -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} > /dev/null && \
${CMAKE_COMMAND} --build ${scratch}/build && $<TARGET_FILE:test_external_plugin> ${scratch}/build/libgraspd_driver_example.so")
set_tests_properties("drivers: a plugin built outside the tree against the installed package loads and runs" PROPERTIES RESOURCE_LOCK build_tree)
