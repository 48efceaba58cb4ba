# graspd_config: reading graspd's YAML and JSON documents (hand models, fingertip clouds,
# requests) and the typed field readers the command-line front end shares.
add_library(graspd_config document_file.cpp json_fields.cpp hand_config.cpp)
target_include_directories(graspd_config PUBLIC ${PROJECT_SOURCE_DIR}/daemon)
target_link_libraries(graspd_config PUBLIC planner_core nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
