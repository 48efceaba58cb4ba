# Tests of graspd's daemon libraries: the grasp sequencer against a fake world, the control loop
# with in-process fake drivers, the configuration, the records, and graspd against mock_world.
graspd_test(test_grasp_sequencer test_grasp_sequencer.cpp)
target_link_libraries(test_grasp_sequencer PRIVATE graspd::sequencer)
graspd_test(test_control_loop test_control_loop.cpp ../support/allocation_guard.cpp)
target_link_libraries(test_control_loop PRIVATE graspd::control)
