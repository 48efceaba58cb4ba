# Google Benchmark programs. Build Release for meaningful numbers:
#   cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release && cmake --build build/release -j2
#   build/release/bench/bench_analysis --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)

add_executable(bench_analysis bench_analysis.cpp seed_grasps.cpp)
target_link_libraries(bench_analysis PRIVATE planner_core benchmark::benchmark)

add_executable(bench_forces bench_forces.cpp seed_grasps.cpp)
target_link_libraries(bench_forces PRIVATE planner_core benchmark::benchmark)

add_executable(bench_online bench_online.cpp)
target_link_libraries(bench_online PRIVATE planner_core graspd_config benchmark::benchmark)
target_compile_definitions(bench_online PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
