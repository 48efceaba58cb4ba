# graspd — real-time grasp-control daemon: top-level build.
cmake_minimum_required(VERSION 3.25)
project(graspd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(GRASPD_WERROR "Treat compiler warnings as errors (CI builds)" OFF)
option(GRASPD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASPD_BUILD_TESTS "Build the Catch2 tests" ON)
option(GRASPD_BUILD_BENCH "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(GRASPD_WERROR)
  add_compile_options(-Werror)
endif()
if(GRASPD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(Qhull REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_library(GLPK_LIBRARY NAMES glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
add_library(glpk::glpk UNKNOWN IMPORTED)
set_target_properties(glpk::glpk PROPERTIES IMPORTED_LOCATION "${GLPK_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}")
# NLopt's C API (its CMake packages for the C and C++ libraries share one name, so look it up
# directly rather than let find_package pick either).
find_library(NLOPT_LIBRARY NAMES nlopt REQUIRED)
find_path(NLOPT_INCLUDE_DIR nlopt.h REQUIRED)
add_library(nlopt::nlopt UNKNOWN IMPORTED)
set_target_properties(nlopt::nlopt PROPERTIES IMPORTED_LOCATION "${NLOPT_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${NLOPT_INCLUDE_DIR}")

add_subdirectory(rt)
add_subdirectory(planner_core)
add_subdirectory(drivers)
add_subdirectory(daemon)
add_subdirectory(mocks)
add_subdirectory(tools)

if(GRASPD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
