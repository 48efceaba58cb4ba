# graspd_wire: the wire formats of the three devices (docs/protocols.md) as pure encoders and
# decoders — no sockets, no threads — so tests, fuzzers, mock_world and the plugins share them.
find_package(ZLIB REQUIRED)
add_library(graspd_wire STATIC src/crc32.cpp src/stream_frame.cpp src/tactile_protocol.cpp
            src/arm_protocol.cpp src/can_protocol.cpp)
add_library(graspd::wire ALIAS graspd_wire)
target_include_directories(graspd_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_wire PRIVATE ZLIB::ZLIB)
set_target_properties(graspd_wire PROPERTIES POSITION_INDEPENDENT_CODE ON)
