# Google Benchmark programs. Build Release in a folder of its own for meaningful numbers
# (docs/benchmarks.md has the commands and the results):
#   cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DGRASPD_BUILD_TESTS=OFF
#   cmake --build build-bench -j2 && build-bench/bench/bench_analysis --benchmark_repetitions=7
find_package(benchmark REQUIRED)

# Under the sanitizers a benchmark measures the sanitizer: the sanitized test build configures
# the programs but builds them only when asked (cmake --build … --target bench_dds). Their files
# are still parsed with these compile commands by the naming check (scripts/check_naming.sh),
# which fails on what would not compile.
if(GRASPD_SANITIZE OR GRASPD_SANITIZE_THREAD)
  set_property(DIRECTORY PROPERTY EXCLUDE_FROM_ALL TRUE)
endif()

add_executable(bench_analysis bench_analysis.cpp seed_grasps.cpp)
target_link_libraries(bench_analysis PRIVATE graspd::planner benchmark::benchmark)

add_executable(bench_forces bench_forces.cpp seed_grasps.cpp)
target_link_libraries(bench_forces PRIVATE graspd::planner benchmark::benchmark)

add_executable(bench_online bench_online.cpp)
target_link_libraries(bench_online PRIVATE graspd::planner graspd::config benchmark::benchmark)
target_compile_definitions(bench_online PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE graspd::planner graspctl_commands benchmark::benchmark)
target_compile_definitions(bench_planner PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_drivers bench_drivers.cpp)
target_link_libraries(bench_drivers PRIVATE graspd::wire graspd::driver_loader mock_world_lib benchmark::benchmark)
target_compile_definitions(bench_drivers PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_drivers graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan)

add_executable(bench_graspd bench_graspd.cpp cyclictest_floor.cpp)
target_link_libraries(bench_graspd PRIVATE graspd::worker graspd::sequencer graspd::control graspd::fake_drivers benchmark::benchmark)
target_compile_definitions(bench_graspd PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# graspd's DDS interface: status delivery on loopback, and graspd in-process (the integration
# tests' rig, tests/daemon/graspd_rig.hpp) driven through DDS.
add_executable(bench_dds bench_dds.cpp)
target_link_libraries(bench_dds PRIVATE graspd::dds graspctl_commands mock_world_lib benchmark::benchmark)
target_include_directories(bench_dds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_dds PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_dds graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan)

# graspd's supervisor under hostile goals (the rig of tests/daemon/graspd_rig.hpp), and the
# planner's cancellation.
add_executable(bench_supervisor bench_supervisor.cpp)
target_link_libraries(bench_supervisor PRIVATE graspd::service mock_world_lib benchmark::benchmark)
target_include_directories(bench_supervisor PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_supervisor PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_supervisor graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan)
