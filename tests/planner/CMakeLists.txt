# Tests of graspd::planner: wrench spaces and hulls, the Q-distance, quality measures, objects
# and contact regions, the hand in the planner's posture vector, the posture optimiser.
graspd_test(test_planner_wrench_spaces test_primitive_wrenches.cpp test_input_validation.cpp
            test_wrench_hull.cpp test_simplicial_hull.cpp test_force_closure.cpp)
graspd_test(test_planner_q_distance test_q_distance.cpp test_q_distance_gradient.cpp)
graspd_test(test_planner_quality_measures test_quality_measures.cpp)
graspd_test(test_planner_objects test_object_shapes.cpp test_solid_clearance.cpp
            test_deviated_quality.cpp test_independent_contact_regions.cpp)
graspd_test(test_planner_hand test_hand_model.cpp test_hand_posture.cpp test_fingertip_contact.cpp)
graspd_test(test_planner_posture_optimizer test_posture_optimizer.cpp test_reference_plans.cpp test_table_plane.cpp
            test_pad_tilt.cpp COST 600)
target_link_libraries(test_planner_posture_optimizer PRIVATE graspctl_commands random_plan_requests)

# The planner's reliability study (docs/robustness.md), run by hand.
add_executable(planner_reliability_study planner_reliability_study.cpp)
target_link_libraries(planner_reliability_study PRIVATE random_plan_requests graspctl_commands)
target_compile_definitions(planner_reliability_study PRIVATE GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
