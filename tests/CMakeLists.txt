# Catch2 v2 tests, arranged by the library they test (tests/<library>/), one executable per
# area, every TEST_CASE registered with CTest. support/ holds what several areas share.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(test_support STATIC support/test_main.cpp support/random_grasps.cpp support/lp_oracles.cpp
            support/reference_plan.cpp)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_support PUBLIC graspd::planner graspd::config Catch2::Catch2)
target_compile_definitions(test_support PUBLIC GRASPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Catch2's runner instantiates libstdc++'s <regex>, where g++ 12 with sanitizers reports a false
# -Wmaybe-uninitialized inside std::function; it is not our code.
set_source_files_properties(support/test_main.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# Plan requests for random objects: the planner's property test and its reliability study.
add_library(random_plan_requests STATIC support/random_plan_requests.cpp)
target_include_directories(random_plan_requests PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(random_plan_requests PUBLIC graspd::config)

# In the sanitized build the tests' own files are compiled at -O1 (still instrumented): they
# drive the libraries, which keep -O2, and a third of the build's time goes to them.
function(graspd_test_options target)
  if(GRASPD_SANITIZE)
    target_compile_options(${target} PRIVATE -O1)
    target_compile_definitions(${target} PRIVATE GRASPD_SANITIZED=1)
  endif()
  if(GRASPD_SANITIZE_THREAD)
    target_compile_definitions(${target} PRIVATE GRASPD_THREAD_SANITIZED=1)
  endif()
endfunction()
graspd_test_options(test_support)
graspd_test_options(random_plan_requests)

# graspd_test(name file… [COST seconds] [LOCK resource] [ENV VAR=value] [LEAK_SUPPRESSIONS file]): one Catch2 executable,
# its test cases prefixed with its name. COST, roughly the longest case's seconds in the sanitized
# build: CTest starts the costly ones first, so that on two cores they run beside the many short
# ones rather than after them. LOCK: a CTest RESOURCE_LOCK, so that no two test cases holding it
# run at once. ENV: an environment variable of every case (and of the processes it starts).
# LEAK_SUPPRESSIONS: LeakSanitizer's suppressions file for them (LSAN_OPTIONS).
function(graspd_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "COST;LOCK;ENV;LEAK_SUPPRESSIONS" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE test_support)
  graspd_test_options(${name})
  set(properties)
  if(arg_COST)
    list(APPEND properties COST ${arg_COST})
  endif()
  if(arg_LOCK)
    list(APPEND properties RESOURCE_LOCK ${arg_LOCK})
  endif()
  if(arg_ENV)
    list(APPEND properties ENVIRONMENT ${arg_ENV})
  endif()
  if(arg_LEAK_SUPPRESSIONS)
    list(APPEND properties ENVIRONMENT_MODIFICATION "LSAN_OPTIONS=set:suppressions=${arg_LEAK_SUPPRESSIONS}")
  endif()
  # --warn NoTests: an entry whose name matches no test case fails instead of passing empty (a
  # ';' in a TEST_CASE name splits it into two such entries).
  if(properties)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests PROPERTIES ${properties})
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests)
  endif()
endfunction()

add_subdirectory(rt)
add_subdirectory(wire)
add_subdirectory(drivers)
add_subdirectory(mocks)
add_subdirectory(daemon)
add_subdirectory(dds)
add_subdirectory(planner_online)
add_subdirectory(planner)
add_subdirectory(config)
add_subdirectory(graspctl)
add_subdirectory(build)

# Builds with clang sanitizers that cannot share this build (tests/sanitizers/): the lock-free
# buffers under ThreadSanitizer, and a libFuzzer target per decoder, 20 s each.
add_test(NAME "sanitizers: ThreadSanitizer stress of the lock-free buffers"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/run_sanitizer_build.sh tsan ${CMAKE_BINARY_DIR}/sanitizer-tsan)
# graspd's threads under ThreadSanitizer (the whole project built with clang and TSan, the
# held-object tests run): built beside the other tests, run as one of the simulated worlds.
add_test(NAME "sanitizers: ThreadSanitizer build of graspd's threads"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/run_service_tsan.sh build ${CMAKE_BINARY_DIR}/sanitizer-tsan-service)
set_tests_properties("sanitizers: ThreadSanitizer build of graspd's threads" PROPERTIES FIXTURES_SETUP service_tsan COST 400)
add_test(NAME "sanitizers: ThreadSanitizer on SIGHUP storms and a stop while a grasp holds"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/run_service_tsan.sh run ${CMAKE_BINARY_DIR}/sanitizer-tsan-service)
set_tests_properties("sanitizers: ThreadSanitizer on SIGHUP storms and a stop while a grasp holds" PROPERTIES
                     FIXTURES_REQUIRED service_tsan RESOURCE_LOCK simulated_world)
add_test(NAME "sanitizers: libFuzzer on every decoder, 20 s each"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/run_sanitizer_build.sh fuzz ${CMAKE_BINARY_DIR}/sanitizer-fuzz 20)
set_tests_properties("sanitizers: ThreadSanitizer stress of the lock-free buffers"
                     "sanitizers: libFuzzer on every decoder, 20 s each" PROPERTIES TIMEOUT 900 COST 300)
