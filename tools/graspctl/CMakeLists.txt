# graspctl: command-line client of graspd (over DDS) and planner front end; its command line is
# CLI11's (Debian libcli11-dev, header-only).
add_library(graspctl_commands
  analyze_command.cpp
  daemon_client.cpp
  forces_command.cpp
  goal_command.cpp
  message_text.cpp
  monitor_commands.cpp
  object_pose_command.cpp
  plan_command.cpp
  plan_svg.cpp
  robustness_command.cpp
  run_plot.cpp
)
target_include_directories(graspctl_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspctl_commands PUBLIC graspd::planner graspd::config graspd::dds)

add_executable(graspctl main.cpp)
target_link_libraries(graspctl PRIVATE graspctl_commands)
install(TARGETS graspctl RUNTIME DESTINATION bin)
