# graspd::planner: the offline planner (namespace graspd::planner) on top of planner_online.
# Throws, allocates and links qhull, GLPK and NLopt; plans fork and join worker threads inside
# one plan (job_pool.hpp). Never linked by the control loop.
add_library(planner
  src/closing_posture.cpp
  src/deviated_quality.cpp
  src/fingertip_contact.cpp
  src/force_closure.cpp
  src/glpk_lp.cpp
  src/grasp_analysis.cpp
  src/grasp_robustness.cpp
  src/held_forces.cpp
  src/independent_contact_regions.cpp
  src/job_pool.cpp
  src/object_shape.cpp
  src/posture_optimizer.cpp
  src/posture_problem.cpp
  src/posture/margin_search.cpp
  src/posture/nlopt_run.cpp
  src/posture/plan_search.cpp
  src/posture/plan_verdict.cpp
  src/posture/slsqp_stage.cpp
  src/posture/stage_runner.cpp
  src/posture/surface_polish.cpp
  src/primitive_wrenches.cpp
  src/q_distance.cpp
  src/q_distance_reference.cpp
  src/q_set.cpp
  src/quality_measures.cpp
  src/simplicial_hull.cpp
  src/solid_clearance.cpp
  src/surface_contact_wrenches.cpp
  src/task_wrench_set.cpp
  src/wrench_hull.cpp
)
add_library(graspd::planner ALIAS planner)
target_include_directories(planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner
  PUBLIC graspd::planner_online Threads::Threads
  PRIVATE Qhull::qhull_r glpk::glpk nlopt::nlopt)
if(GRASPD_SANITIZE_THREAD)
  target_compile_options(planner PRIVATE -fno-sanitize=thread)  # why: the top-level CMakeLists.txt
endif()
