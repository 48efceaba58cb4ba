# graspd::records: the record directory — grasp records and flight-recorder dumps, written
# atomically (temporary file, fsync, rename).
add_library(graspd_records STATIC
  src/atomic_file.cpp
  src/record_directory.cpp
)
add_library(graspd::records ALIAS graspd_records)
target_include_directories(graspd_records PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_records PUBLIC graspd::control graspd::config)
