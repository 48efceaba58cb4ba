# Tests of the wire formats (drivers/wire): encoders, decoders and every malformed case.
graspd_test(test_wire test_stream_frame.cpp test_device_protocols.cpp test_protocol_examples.cpp)
target_link_libraries(test_wire PRIVATE graspd::wire)
graspd_test(test_can_records test_can_records.cpp)
target_link_libraries(test_can_records PRIVATE graspd::transport)
