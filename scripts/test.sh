#!/usr/bin/env bash
# Builds graspd with warnings as errors and AddressSanitizer + UndefinedBehaviorSanitizer, checks
# the naming convention of .clang-tidy on the project's files, then runs every test through
# CTest. Installs its own dependencies first (scripts/setup.sh).
#
# The work that has no time bound, the ThreadSanitizer build of graspd's threads and then the
# naming check, runs beside the tests in the SCHED_IDLE class (chrt --idle): it takes only the CPU
# the tests leave idle, and a test's thread that wakes takes its core back at once. The timed
# tests, the simulated world and DDS processes, run one at a time (RUN_SERIAL) and keep about 0.8
# of the two cores idle (42 % idle over a held-object case, measured on a 2-core VM like CI's);
# the same work at normal priority beside them made them fail (a busy second core starved the
# world past the drivers' stale time). The ThreadSanitizer cases run last, once their build is
# done (in CTest alone, its fixture builds them).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
build=build/test
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASPD_WERROR=ON -DGRASPD_SANITIZE=ON
cmake --build "$build" -j2

tsan_build="$build/sanitizer-tsan-service"
(
  chrt --idle 0 bash tests/sanitizers/run_service_tsan.sh build "$tsan_build" > "$build/tsan-service-build.log" 2>&1 ||
    { cat "$build/tsan-service-build.log" >&2; echo "test: the ThreadSanitizer build failed (log above)" >&2; exit 1; }
  chrt --idle 0 bash scripts/check_naming.sh "$build"
) &
background=$!

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
ctest --test-dir "$build" -j2 --output-on-failure -LE service_tsan || failed=1
wait "$background" || failed=1
ctest --test-dir "$build" --output-on-failure -L service_tsan || failed=1
exit "$failed"
