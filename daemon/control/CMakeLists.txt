# graspd::control: the control loop and what it calls each period. Real-time code: it links only
# planner_core's real-time library, rt/ and the driver interface (checked below), so nothing of
# the planner, the configuration readers or DDS can reach the loop.
add_library(graspd_control STATIC
  src/command_limiter.cpp
  src/control_loop.cpp
  src/fault_description.cpp
  src/sample_check.cpp
  src/fingertip_contacts.cpp
  src/flight_recorder.cpp
)
add_library(graspd::control ALIAS graspd_control)
target_include_directories(graspd_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set(graspd_control_links graspd::planner_online graspd::rt graspd::driver_interface)
target_link_libraries(graspd_control PUBLIC ${graspd_control_links})
foreach(forbidden graspd::planner graspd::config planner graspd_config)
  if(forbidden IN_LIST graspd_control_links)
    message(FATAL_ERROR "graspd::control is real-time code and must not link ${forbidden}")
  endif()
endforeach()
