# Tests of rt/ (and the spdlog drain of its log queue). The lock-free buffers are also built with
# ThreadSanitizer by tests/sanitizers/.
graspd_test(test_rt test_lock_free_buffers.cpp test_timing.cpp test_thread_setup.cpp test_rt_log_queue.cpp
            ../support/allocation_guard.cpp)
target_link_libraries(test_rt PRIVATE graspd::rt graspd::logging)
add_executable(rt_jitter_report rt_jitter_report.cpp)
target_link_libraries(rt_jitter_report PRIVATE graspd::rt)
add_test(NAME "rt: jitter report, 1 kHz for 10 s" COMMAND rt_jitter_report)
# The reading of cyclictest's histogram that bench_graspd compares the loop with.
graspd_test(test_cyclictest_floor test_cyclictest_floor.cpp ${PROJECT_SOURCE_DIR}/bench/cyclictest_floor.cpp)
