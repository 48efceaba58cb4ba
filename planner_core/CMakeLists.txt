# planner_core: the mathematics of graspd (models, grasp analysis, Q-distance, LPs).
# A plain library: no I/O, no DDS, no drivers; the offline planner alone forks and joins worker
# threads inside a plan (job_pool.hpp).
add_library(planner_core
  src/closing_posture.cpp
  src/contact.cpp
  src/contact_stop.cpp
  src/deviated_quality.cpp
  src/dense_simplex.cpp
  src/external_wrench_set.cpp
  src/finger_kinematics.cpp
  src/fingertip_mapping.cpp
  src/flexible_joint_law.cpp
  src/force_closure.cpp
  src/force_optimizer.cpp
  src/force_verification.cpp
  src/friction_cone.cpp
  src/glpk_lp.cpp
  src/grasp_analysis.cpp
  src/grasp_matrix.cpp
  src/grasp_properties.cpp
  src/grasp_robustness.cpp
  src/hand_jacobian.cpp
  src/hand_model.cpp
  src/hand_posture.cpp
  src/independent_contact_regions.cpp
  src/object_shape.cpp
  src/posture_problem.cpp
  src/posture_optimizer.cpp
  src/posture_stages.cpp
  src/job_pool.cpp
  src/solid_clearance.cpp
  src/primitive_wrenches.cpp
  src/q_distance.cpp
  src/q_distance_reference.cpp
  src/q_set.cpp
  src/quality_measures.cpp
  src/robust_force_problem.cpp
  src/simplicial_hull.cpp
  src/surface_contact_wrenches.cpp
  src/tactile_centroid.cpp
  src/task_wrench_set.cpp
  src/wrench_hull.cpp
)
target_include_directories(planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE Qhull::qhull_r glpk::glpk nlopt::nlopt)
