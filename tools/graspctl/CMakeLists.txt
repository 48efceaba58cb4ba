# graspctl: command-line client and planner front end.
add_library(graspctl_commands
  analyze_command.cpp
  forces_command.cpp
  plan_command.cpp
  plan_svg.cpp
  robustness_command.cpp
)
target_include_directories(graspctl_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspctl_commands PUBLIC graspd::planner graspd::config)

add_executable(graspctl main.cpp)
target_link_libraries(graspctl PRIVATE graspctl_commands)
install(TARGETS graspctl RUNTIME DESTINATION bin)
