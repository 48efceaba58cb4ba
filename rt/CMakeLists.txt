# rt/: real-time building blocks (POSIX only — no Eigen, no planner, no DDS): the periodic loop,
# timing histograms, real-time thread set-up, lock-free data across threads, the RT-safe log
# queue. Position-independent, because the driver plugins (shared libraries) link it.
add_library(graspd_rt STATIC
  src/periodic_loop.cpp
  src/timing_histogram.cpp
  src/thread_setup.cpp
  src/rt_log_queue.cpp)
add_library(graspd::rt ALIAS graspd_rt)
target_include_directories(graspd_rt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(graspd_rt PUBLIC Threads::Threads)
set_target_properties(graspd_rt PROPERTIES POSITION_INDEPENDENT_CODE ON)
