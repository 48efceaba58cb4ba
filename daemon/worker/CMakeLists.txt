# graspd::worker: the worker thread — the offline planner for new goals and the robust force
# problem of a held grasp, handed to the loop through rt/ buffers.
add_library(graspd_worker STATIC
  src/grasp_worker.cpp
  src/held_grasp_forces.cpp
)
add_library(graspd::worker ALIAS graspd_worker)
target_include_directories(graspd_worker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_worker PUBLIC graspd::control graspd::config graspd::planner)
