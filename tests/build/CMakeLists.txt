# Build tests: the compiler keeps the real-time contract. Two probes link only
# graspd::planner_online (what graspd's control loop links). They are not part of `all`; CTest
# builds them: the one including a real-time header must build, the one including a planner
# header must fail — because the planner's include root is not on its path, not for another
# reason (the test checks the compiler's message).
add_executable(rt_probe_online_header EXCLUDE_FROM_ALL rt_probe_online_header.cpp)
target_link_libraries(rt_probe_online_header PRIVATE graspd::planner_online)
add_executable(rt_probe_planner_header EXCLUDE_FROM_ALL rt_probe_planner_header.cpp)
target_link_libraries(rt_probe_planner_header PRIVATE graspd::planner_online)

add_test(NAME "build: a real-time-only target builds with real-time headers"
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target rt_probe_online_header)
add_test(NAME "build: a real-time-only target cannot include a planner header"
         COMMAND sh -c "out=$(${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target rt_probe_planner_header 2>&1); rc=$?; echo \"$out\"; test $rc -ne 0 && echo \"$out\" | grep -q 'planner/posture_optimizer.hpp: No such file'")
set_tests_properties("build: a real-time-only target builds with real-time headers"
                     "build: a real-time-only target cannot include a planner header"
                     PROPERTIES RESOURCE_LOCK build_tree)

# Installation: `cmake --install` into a scratch prefix puts binaries, plugins, headers, config
# and the systemd unit in their FHS places; the installed graspd checks the installed config;
# systemd-analyze verifies the installed unit.
add_test(NAME "build: cmake --install puts graspd, plugins, config and the unit in their FHS places"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/install-check)
set_tests_properties("build: cmake --install puts graspd, plugins, config and the unit in their FHS places"
                     PROPERTIES RESOURCE_LOCK build_tree)
