# graspd::logging: spdlog on the normal threads, fed by the control loop's RT-safe log queue;
# outside text made printable for log lines.
find_package(spdlog REQUIRED)
add_library(graspd_logging STATIC src/printable_text.cpp src/rt_log_drain.cpp)
add_library(graspd::logging ALIAS graspd_logging)
target_include_directories(graspd_logging PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_logging PUBLIC graspd::rt spdlog::spdlog)
