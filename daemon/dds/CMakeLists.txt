# graspd::dds_types: the C++ types of graspd.idl and their CDR serialisation, generated at build
# time by fastddsgen (Debian's fastddsgen 2.3, for Fast DDS 2.9); nothing generated is kept in the
# repository. The generated folder lies outside the source tree's folder names, so the naming
# check of .clang-tidy, which is for our own code, leaves it alone.
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(GRASPD_FASTDDSGEN fastddsgen REQUIRED)

set(generated ${CMAKE_BINARY_DIR}/generated/dds)
set(generated_sources ${generated}/graspd.cxx ${generated}/graspdPubSubTypes.cxx)
set(generated_headers ${generated}/graspd.h ${generated}/graspdPubSubTypes.h)
add_custom_command(
  OUTPUT ${generated_sources} ${generated_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}
  COMMAND ${GRASPD_FASTDDSGEN} -replace -d ${generated} ${CMAKE_CURRENT_SOURCE_DIR}/graspd.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/graspd.idl
  COMMENT "fastddsgen: daemon/dds/graspd.idl"
  VERBATIM)

add_library(graspd_dds_types STATIC ${generated_sources} ${generated_headers})
add_library(graspd::dds_types ALIAS graspd_dds_types)
# SYSTEM and -w: the generated code's warnings are fastddsgen's, not ours (-Werror stays on ours).
target_include_directories(graspd_dds_types SYSTEM PUBLIC ${generated})
target_compile_options(graspd_dds_types PRIVATE -w)
target_link_libraries(graspd_dds_types PUBLIC fastrtps fastcdr)

# graspd::dds: the participant and QoS of graspd's topics, the conversions between the DDS types
# and graspd's own, and the adapter that serves them from a GraspService (graspd) — graspctl's
# client commands use the same participant and conversions.
add_library(graspd_dds STATIC
  src/dds_adapter.cpp
  src/dds_participant.cpp
  src/fastdds_log.cpp
  src/goal_from_request.cpp
  src/goal_message.cpp
  src/goal_results.cpp
  src/message_bounds.cpp
  src/object_pose_inbox.cpp
  src/plan_message.cpp
  src/status_message.cpp
)
add_library(graspd::dds ALIAS graspd_dds)
target_include_directories(graspd_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_dds PUBLIC graspd::dds_types graspd::service)
