# graspd_transport: POSIX sockets for the driver I/O threads (TCP, SocketCAN, SOCK_SEQPACKET).
add_library(graspd_transport STATIC src/socket_fd.cpp)
add_library(graspd::transport ALIAS graspd_transport)
target_include_directories(graspd_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(graspd_transport PUBLIC graspd::rt graspd::driver_interface)
set_target_properties(graspd_transport PROPERTIES POSITION_INDEPENDENT_CODE ON)
