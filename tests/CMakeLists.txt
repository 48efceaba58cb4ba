# Catch2 v2 tests, one executable per area, every TEST_CASE registered with CTest.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(test_support STATIC support/test_main.cpp support/random_grasps.cpp support/lp_oracles.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC planner_core Catch2::Catch2)
# Catch2's runner instantiates libstdc++'s <regex>, where g++ 12 with sanitizers reports a false
# -Wmaybe-uninitialized inside std::function; it is not our code.
set_source_files_properties(support/test_main.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# Plan requests for random objects: the planner's property test and its reliability study.
add_library(random_plan_requests STATIC support/random_plan_requests.cpp)
target_include_directories(random_plan_requests PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(random_plan_requests PUBLIC graspd_config)

function(graspd_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE test_support)
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()

graspd_test(test_contact_models test_friction_cone.cpp test_primitive_wrenches.cpp test_input_validation.cpp)
graspd_test(test_grasp_matrices test_grasp_matrix.cpp test_hand_jacobian.cpp)
graspd_test(test_dense_simplex test_dense_simplex.cpp)
graspd_test(test_q_distance test_q_distance.cpp test_q_distance_gradient.cpp)
graspd_test(test_force_closure test_force_closure.cpp test_wrench_hull.cpp test_simplicial_hull.cpp)
graspd_test(test_quality_measures test_quality_measures.cpp)
graspd_test(test_object_shapes test_object_shapes.cpp test_solid_clearance.cpp test_deviated_quality.cpp
            test_independent_contact_regions.cpp)
graspd_test(test_force_optimizer test_force_optimizer.cpp)
graspd_test(test_graspctl test_graspctl_analyze.cpp test_graspctl_forces.cpp test_graspctl_plan.cpp)
target_link_libraries(test_graspctl PRIVATE graspctl_commands)

# The real binary, end to end: the demo grasp analyses, a bad document fails with a clear line.
add_test(NAME "graspctl: analyze the seed cylinder grasp"
         COMMAND graspctl analyze ${PROJECT_SOURCE_DIR}/config/grasps/seed_cylinder_five_finger.json)
set_tests_properties("graspctl: analyze the seed cylinder grasp" PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"force_closure\": true")
add_test(NAME "graspctl: analyze rejects a bad friction with a named field"
         COMMAND sh -c "echo '{\"contacts\": [], \"friction\": -1}' | $<TARGET_FILE:graspctl> analyze - ; test $? -eq 1")
set_tests_properties("graspctl: analyze rejects a bad friction with a named field" PROPERTIES
                     PASS_REGULAR_EXPRESSION "graspctl analyze: contacts")

# Online control pieces; allocation_guard.cpp counts every heap allocation of this executable.
graspd_test(test_online_control test_finger_kinematics.cpp test_online_control.cpp test_seed_scenario.cpp
            support/allocation_guard.cpp)
target_link_libraries(test_online_control PRIVATE graspd_config)
target_compile_definitions(test_online_control PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(test_graspctl PRIVATE graspd_config)
target_compile_definitions(test_graspctl PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME "graspctl: plan the seed cylinder task"
         COMMAND graspctl plan ${PROJECT_SOURCE_DIR}/config/scenarios/seed_cylinder_task.yaml)
set_tests_properties("graspctl: plan the seed cylinder task" PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"feasible\": true")
add_test(NAME "graspctl: plan rejects a negative radius with a named field"
         COMMAND sh -c "sed -e 's/radius: 0.0225/radius: -1/' -e 's#[.][.]/hands/#${PROJECT_SOURCE_DIR}/config/hands/#' ${PROJECT_SOURCE_DIR}/config/scenarios/seed_cylinder.yaml > plan_bad_radius.yaml && $<TARGET_FILE:graspctl> plan plan_bad_radius.yaml; test $? -eq 1")
set_tests_properties("graspctl: plan rejects a negative radius with a named field" PROPERTIES
                     PASS_REGULAR_EXPRESSION "graspctl plan: object.dimensions.radius")

# The offline planner: hand models, derivatives, the two-stage optimisation, robustness.
graspd_test(test_planner test_hand_model.cpp test_hand_posture.cpp test_posture_optimizer.cpp)
target_link_libraries(test_planner PRIVATE graspd_config graspctl_commands random_plan_requests)
target_compile_definitions(test_planner PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME "graspctl: forces for the seed posture of Fig. 7.6"
         COMMAND graspctl forces ${PROJECT_SOURCE_DIR}/config/forces/seed_posture_fig7_6.json)
set_tests_properties("graspctl: forces for the seed posture of Fig. 7.6" PROPERTIES
                     PASS_REGULAR_EXPRESSION "\"feasible\": true")

# The planner's reliability study (docs/robustness.md), run by hand.
add_executable(planner_reliability_study planner_reliability_study.cpp)
target_link_libraries(planner_reliability_study PRIVATE random_plan_requests graspctl_commands)
target_compile_definitions(planner_reliability_study PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
