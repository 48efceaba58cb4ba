# graspd_driver_loader: dlopen of driver plugins with the ABI check (used by graspd and tests).
add_library(graspd_driver_loader STATIC src/plugin_loader.cpp)
add_library(graspd::driver_loader ALIAS graspd_driver_loader)
target_include_directories(graspd_driver_loader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_driver_loader PUBLIC graspd::driver_interface PRIVATE ${CMAKE_DL_LIBS})
# No plugin directory is compiled in (an installed graspd must not search a build tree's path,
# which anyone may create under /tmp): the loader finds its defaults from the executable.
