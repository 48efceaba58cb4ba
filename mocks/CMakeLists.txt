# mocks/: the simulated world (hand with flexible joints, arm, object, tactile sheet) that speaks
# the three wire formats, with fault injection; a library for in-process tests and the
# mock_world program. Uses the drivers' wire formats and transport, and planner_core's models
# (shapes, finger kinematics, fingertip mapping) through graspd::config's hand and object files.
# Two physics back ends: the project's penalty world and MuJoCo (Debian's libmujoco-dev).
add_library(mock_world_lib STATIC
  world/src/rigid_object.cpp world/src/hand_simulation.cpp world/src/arm_simulation.cpp
  world/src/tactile_simulation.cpp world/src/world_simulation.cpp world/src/world_config.cpp
  world/src/stream_server.cpp world/src/mock_world.cpp world/src/world_physics.cpp world/src/fingertip_sphere.cpp
  world/src/mjcf_model.cpp world/src/mujoco_simulation.cpp)
target_include_directories(mock_world_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/world/include)
target_link_libraries(mock_world_lib PUBLIC graspd::config graspd::planner graspd::wire graspd::transport graspd::rt
                      PRIVATE mujoco::mujoco)
if(GRASPD_SANITIZE_THREAD)
  # The world is the test's, not graspd's: it talks to graspd only over sockets, and its 10 kHz
  # physics must keep real time beside an instrumented graspd on two cores.
  target_compile_options(mock_world_lib PRIVATE -fno-sanitize=thread)
endif()

add_executable(mock_world mock_world_main.cpp)
target_link_libraries(mock_world PRIVATE mock_world_lib)
install(TARGETS mock_world RUNTIME DESTINATION bin)

# In-process fake drivers (no sockets) for the control loop's tests and benchmarks.
add_library(graspd_fake_drivers INTERFACE)
add_library(graspd::fake_drivers ALIAS graspd_fake_drivers)
target_include_directories(graspd_fake_drivers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/fakes/include)
target_link_libraries(graspd_fake_drivers INTERFACE graspd::driver_interface)
