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
option(GRASPD_SANITIZE_THREAD "Build with ThreadSanitizer (tests/sanitizers/run_service_tsan.sh builds it with clang)" OFF)
if(GRASPD_SANITIZE AND GRASPD_SANITIZE_THREAD)
  message(FATAL_ERROR "GRASPD_SANITIZE (ASan + UBSan) and GRASPD_SANITIZE_THREAD cannot share a build")
endif()
option(GRASPD_BUILD_TESTS "Build the Catch2 tests" ON)
option(GRASPD_BUILD_BENCH "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(GRASPD_WERROR)
  add_compile_options(-Werror)
endif()
if(GRASPD_SANITIZE)
  # UBSan's alignment, null, pointer-overflow and object-size checks instrument every Eigen
  # element access: they made a sanitized build 2.6 times slower to compile (55 s against 21 s
  # for one Eigen-heavy test file) and the tests slower to run, and AddressSanitizer already
  # traps null and out-of-object accesses. Every other UBSan check stays (integer overflow,
  # shifts, array bounds, float casts, enum and bool values, vptr, missing returns).
  # -g1: line tables are all a sanitizer's stack trace needs, at 60 % of full debug info's cost.
  set(graspd_sanitizers -fsanitize=address,undefined
      -fno-sanitize=alignment,null,pointer-overflow,object-size)
  add_compile_options(${graspd_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1)
  add_link_options(${graspd_sanitizers})
endif()
if(GRASPD_SANITIZE_THREAD)
  # graspd's threads (loop, supervisor, worker, intake, the drivers' I/O threads and the
  # simulated world) under ThreadSanitizer. planner_core's two libraries are left uninstrumented:
  # they are functions of their arguments (the worker's force LP among them), instrumented they
  # ran the seed task's plan out of its 60 s budget, and the planner's threads hand results over
  # by mutex and join, which TSan still sees through its interceptors.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(Qhull REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(mujoco 2.2 REQUIRED)  # mock_world's MuJoCo engine (mocks/)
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
add_subdirectory(systemd)
add_subdirectory(config)

if(GRASPD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
