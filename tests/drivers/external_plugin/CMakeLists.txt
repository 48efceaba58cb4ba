# A driver plugin built outside graspd's tree against the installed graspdDrivers package: the
# proof that a site can write its own plugin from the installed headers alone.
cmake_minimum_required(VERSION 3.25)
project(example_graspd_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(graspdDrivers 0.1 REQUIRED)
add_library(graspd_driver_example MODULE example_tactile_driver.cpp)
target_link_libraries(graspd_driver_example PRIVATE graspd::driver_interface graspd::rt)
set_target_properties(graspd_driver_example PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
