# graspd::config: reading graspd's YAML and JSON documents (hand models, fingertip clouds) and
# validating plan requests — the one place that turns a document into typed, checked settings,
# shared by graspctl and graspd so both answer a bad request with the same message.
# Headers under include/config/ (its own include root: linking this exports nothing else).
add_library(graspd_config
  src/document_file.cpp
  src/force_problem_document.cpp
  src/hand_config.cpp
  src/json_fields.cpp
  src/plan_file.cpp
  src/plan_request.cpp
  src/planned_grasp.cpp
  src/table_plane.cpp
  src/object_relocation.cpp
  src/daemon_config.cpp
  src/dds_security_files.cpp
)
add_library(graspd::config ALIAS graspd_config)
target_include_directories(graspd_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_config PUBLIC graspd::planner nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
