# graspd::sequencer: the grasp procedure (seed §6.1, §7.2.2) as a plain state machine — no
# threads, sockets or clocks, so tests drive it with fakes.
add_library(graspd_sequencer STATIC
  src/approach_planner.cpp
  src/closing_preshape.cpp
  src/object_pose_source.cpp
  src/object_position_fit.cpp
  src/grasp_motion.cpp
  src/lift_off.cpp
  src/grasp_sequencer.cpp
  src/grasp_state.cpp
  src/sequencer_object_placement.cpp
  src/sequencer_put_down.cpp
  src/sequencer_turn_back.cpp
  src/sequencer_regrasp.cpp
  src/sequencer_states.cpp
)
add_library(graspd::sequencer ALIAS graspd_sequencer)
target_include_directories(graspd_sequencer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_sequencer PUBLIC graspd::worker graspd::control graspd::config)
