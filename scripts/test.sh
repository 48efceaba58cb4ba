#!/usr/bin/env bash
# Builds graspd with warnings as errors and AddressSanitizer + UndefinedBehaviorSanitizer, then
# runs every test through CTest while the naming convention of .clang-tidy is checked on the
# project's files beside it (at the lowest CPU priority: it fills what the tests leave idle, and
# CI's two cores are its time budget). Installs its own dependencies first (scripts/setup.sh).
# Exits non-zero when the build, a test or the naming check fails.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
build=build/test
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASPD_WERROR=ON -DGRASPD_SANITIZE=ON
cmake --build "$build" -j2
nice -n 19 bash scripts/check_naming.sh "$build" > "$build/check-naming.out" 2>&1 &
naming=$!
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
tests=0
ctest --test-dir "$build" -j2 --output-on-failure || tests=$?
naming_status=0
wait "$naming" || naming_status=$?
cat "$build/check-naming.out"
if [ "$tests" -ne 0 ] || [ "$naming_status" -ne 0 ]; then
  echo "test.sh: ctest exit $tests, naming check exit $naming_status" >&2
  exit 1
fi
