# graspd::planner_online: the real-time side of the mathematics (namespace graspd::online).
# Eigen only — no qhull, GLPK or NLopt may reach this target (checked below at configure time).
# Per-cycle calls are noexcept and allocation-free; constructors validate and may throw.
add_library(planner_online
  src/contact.cpp
  src/contact_detector.cpp
  src/contact_stop.cpp
  src/dense_simplex.cpp
  src/external_wrench_set.cpp
  src/finger_kinematics.cpp
  src/fingertip_mapping.cpp
  src/flexible_joint_law.cpp
  src/force_optimizer.cpp
  src/force_verification.cpp
  src/friction_cone.cpp
  src/grasp_matrix.cpp
  src/grasp_properties.cpp
  src/hand_jacobian.cpp
  src/hand_model.cpp
  src/hand_posture.cpp
  src/joint_layout.cpp
  src/robust_force_problem.cpp
  src/tactile_centroid.cpp
)
add_library(graspd::planner_online ALIAS planner_online)
target_include_directories(planner_online PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(planner_online PUBLIC Eigen3::Eigen)
if(GRASPD_SANITIZE_THREAD)
  target_compile_options(planner_online PRIVATE -fno-sanitize=thread)  # why: the top-level CMakeLists.txt
endif()

get_target_property(online_links planner_online LINK_LIBRARIES)
if(NOT online_links STREQUAL "Eigen3::Eigen")
  message(FATAL_ERROR "planner_online must depend on Eigen only, links: ${online_links}")
endif()
