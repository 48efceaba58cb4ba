# Tests of graspd's daemon libraries: the grasp sequencer against a fake world, the control loop
# with in-process fake drivers, the configuration, the records, and graspd against mock_world.
graspd_test(test_grasp_sequencer test_grasp_sequencer.cpp)
target_link_libraries(test_grasp_sequencer PRIVATE graspd::sequencer)
graspd_test(test_control_loop test_control_loop.cpp ../support/allocation_guard.cpp)
target_link_libraries(test_control_loop PRIVATE graspd::control graspd::fake_drivers)
graspd_test(test_command_limiter test_command_limiter.cpp)
target_link_libraries(test_command_limiter PRIVATE graspd::control)
graspd_test(test_sample_checks test_sample_checks.cpp ../support/allocation_guard.cpp)
target_link_libraries(test_sample_checks PRIVATE graspd::control graspd::fake_drivers)
graspd_test(test_daemon_config test_daemon_config.cpp test_dds_security_config.cpp)
target_link_libraries(test_daemon_config PRIVATE graspd::config)
target_compile_definitions(test_daemon_config PRIVATE GRASPD_EXECUTABLE="$<TARGET_FILE:graspd>")
add_dependencies(test_daemon_config graspd)
graspd_test(test_records test_records.cpp)
target_link_libraries(test_records PRIVATE graspd::records)
# One simulated world at a time (LOCK simulated_world): two side by side starved each other's
# world thread past the hand driver's stale time. Beside the other tests they run since the world
# thread, graspd's loop and its drivers' I/O threads are SCHED_FIFO (60, 80, 70; config/sim/):
# a planner test beside them takes only what those leave (docs/benchmarks.md, "CI time"). Beside
# the ThreadSanitizer build the device-fault case once heard hand_fault 3 through the heartbeat
# first, not the fault frame its expected text names; the COST order below has so far started
# the worlds after that build, which nothing enforces (docs/benchmarks.md, "Tried and reverted").
graspd_test(test_graspd_integration test_graspd_integration.cpp ../support/allocation_guard.cpp COST 200 LOCK simulated_world)
target_link_libraries(test_graspd_integration PRIVATE graspd::service mock_world_lib)
add_dependencies(test_graspd_integration graspd)
# Real plugins against device servers written from docs/protocols.md (tests/support/doc_device_servers.cpp).
graspd_test(test_hostile_devices test_hostile_devices.cpp ../support/doc_device_servers.cpp COST 20)
target_link_libraries(test_hostile_devices PRIVATE graspd::service mock_world_lib)
add_dependencies(test_hostile_devices graspd)
graspd_test(test_grasp_geometry test_grasp_geometry.cpp)
target_link_libraries(test_grasp_geometry PRIVATE graspd::sequencer)
graspd_test(test_object_pose_source test_object_pose_source.cpp)
target_link_libraries(test_object_pose_source PRIVATE graspd::sequencer)
graspd_test(test_regrasp test_regrasp.cpp)
target_link_libraries(test_regrasp PRIVATE graspd::sequencer)
graspd_test(test_lift_off test_lift_off.cpp)
target_link_libraries(test_lift_off PRIVATE graspd::sequencer)
graspd_test(test_held_object test_held_object.cpp)
target_link_libraries(test_held_object PRIVATE graspd::sequencer)
# A held object in the simulated world: torque relief, HELD after a reset, the put-down at a stop.
graspd_test(test_held_in_world test_held_in_world.cpp COST 150 LOCK simulated_world)
target_link_libraries(test_held_in_world PRIVATE graspd::service mock_world_lib)
add_dependencies(test_held_in_world graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan)
# Goal after goal on one world, each from where the last put the object down.
graspd_test(test_consecutive_goals test_consecutive_goals.cpp COST 200 LOCK simulated_world)
target_link_libraries(test_consecutive_goals PRIVATE graspd::service mock_world_lib)
add_dependencies(test_consecutive_goals graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan)
# The object off its declared pose, with and without re-planning (docs/robustness.md; hidden).
graspd_test(test_pose_error_study test_pose_error_study.cpp COST 10 LOCK simulated_world)
target_link_libraries(test_pose_error_study PRIVATE graspd::service mock_world_lib)
add_dependencies(test_pose_error_study graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan)
graspd_test(test_plan_cancel test_plan_cancel.cpp)
target_link_libraries(test_plan_cancel PRIVATE graspd::worker graspd::config)
graspd_test(test_worker_schedule test_worker_schedule.cpp)
target_link_libraries(test_worker_schedule PRIVATE graspd::worker)
graspd_test(test_log_text test_log_text.cpp)
target_link_libraries(test_log_text PRIVATE graspd::logging)
graspd_test(test_grasp_state_file test_grasp_state_file.cpp)
target_link_libraries(test_grasp_state_file PRIVATE graspd::service)
graspd_test(test_systemd_notifier test_systemd_notifier.cpp)
target_link_libraries(test_systemd_notifier PRIVATE graspd::service)
graspd_test(test_held_forces_at_plan test_held_forces_at_plan.cpp)
target_link_libraries(test_held_forces_at_plan PRIVATE graspd::worker graspd::sequencer graspd::config)
