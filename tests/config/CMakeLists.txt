# Tests of graspd::config: plan-request validation, shared by graspctl and graspd.
graspd_test(test_config_plan_request test_plan_request.cpp)
target_compile_definitions(test_config_plan_request PRIVATE GRASPCTL_BINARY="$<TARGET_FILE:graspctl>")
add_dependencies(test_config_plan_request graspctl)
graspd_test(test_object_relocation test_object_relocation.cpp)
graspd_test(test_plan_file test_plan_file.cpp)
