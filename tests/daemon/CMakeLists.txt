# Tests of graspd's daemon libraries: the grasp sequencer against a fake world, the control loop
# with in-process fake drivers, the configuration, the records, and graspd against mock_world.
graspd_test(test_grasp_sequencer test_grasp_sequencer.cpp)
target_link_libraries(test_grasp_sequencer PRIVATE graspd::sequencer)
graspd_test(test_control_loop test_control_loop.cpp ../support/allocation_guard.cpp)
target_link_libraries(test_control_loop PRIVATE graspd::control graspd::fake_drivers)
graspd_test(test_daemon_config test_daemon_config.cpp)
target_link_libraries(test_daemon_config PRIVATE graspd::config)
target_compile_definitions(test_daemon_config PRIVATE GRASPD_EXECUTABLE="$<TARGET_FILE:graspd>")
add_dependencies(test_daemon_config graspd)
graspd_test(test_records test_records.cpp)
target_link_libraries(test_records PRIVATE graspd::records)
# One graspd and one simulated world at a time: each needs about a core (a 1 kHz loop, a 10 kHz
# physics world), and two side by side under the sanitizers starved the world's thread past the
# hand driver's stale time (a hand_link fault in the middle of a grasp).
graspd_test(test_graspd_integration test_graspd_integration.cpp COST 200 LOCK simulated_world)
target_link_libraries(test_graspd_integration PRIVATE graspd::service mock_world_lib)
add_dependencies(test_graspd_integration graspd)
graspd_test(test_grasp_geometry test_grasp_geometry.cpp)
target_link_libraries(test_grasp_geometry PRIVATE graspd::sequencer)
