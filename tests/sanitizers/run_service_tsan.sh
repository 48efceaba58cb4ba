#!/usr/bin/env bash
# graspd's own threads under ThreadSanitizer: a clang build of the whole project with
# GRASPD_SANITIZE_THREAD (the top-level CMakeLists.txt says what is left uninstrumented and why),
# of which only the held-object tests and the driver plugins are built, then the cases that
# cross graspd's threads from outside while a grasp runs (SIGHUP storms, a stop while holding).
#   run_service_tsan.sh build BUILD_DIR   configure and build
#   run_service_tsan.sh run BUILD_DIR     run the cases (halt at the first race)
set -euo pipefail
mode=$1 build=$2
root="$(cd "$(dirname "$0")/../.." && pwd)"
if [ "$mode" = build ]; then
  # Ninja and a unity build, as scripts/test.sh's build (181 s alone here file by file, 98 s as
  # a unity build: docs/benchmarks.md); a tree configured earlier with make is set up anew.
  if [ -f "$build/CMakeCache.txt" ] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$build/CMakeCache.txt"; then
    rm -rf "$build"
  fi
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DGRASPD_SANITIZE_THREAD=ON -DGRASPD_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON > "$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 1; }
  cmake --build "$build" -j2 --target test_held_in_world graspd_driver_dlr_hit2 graspd_driver_pa10 graspd_driver_tekscan
  exit
fi
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
for case in "SIGHUP*" "A stop while holding*"; do
  "$build/tests/daemon/test_held_in_world" "$case"
done
