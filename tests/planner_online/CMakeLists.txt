# Tests of graspd::planner_online (GLPK and the planner appear only as independent oracles).
graspd_test(test_online_contacts test_friction_cone.cpp test_grasp_matrix.cpp test_hand_jacobian.cpp)
graspd_test(test_online_force_optimizer test_dense_simplex.cpp test_force_optimizer.cpp
            test_seed_scenario.cpp)
# The control-loop pieces; allocation_guard.cpp counts every heap allocation of this executable.
graspd_test(test_online_control test_finger_kinematics.cpp test_online_control.cpp
            test_realtime_contract.cpp
            ../support/allocation_guard.cpp)
