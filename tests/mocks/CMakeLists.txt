# Tests of the simulated world (mocks/): its physics and its tactile sheet against hand
# calculations and planner_online's geometry.
graspd_test(test_mock_world test_world_physics.cpp test_tactile_simulation.cpp)
target_link_libraries(test_mock_world PRIVATE mock_world_lib)
# The MuJoCo engine against the same hand calculations.
graspd_test(test_mujoco_world test_mujoco_world.cpp)
target_link_libraries(test_mujoco_world PRIVATE mock_world_lib mujoco::mujoco)
