#!/usr/bin/env bash
# Builds graspd with warnings as errors and AddressSanitizer + UndefinedBehaviorSanitizer, checks
# the naming convention of .clang-tidy on the project's files, then runs every test through
# CTest. Installs its own dependencies first (scripts/setup.sh). The naming check does not run
# beside the tests: several of them bound times (fault detection, loop rates), and a busy second
# core made those fail.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
build=build/test
# A unity build (CMake joins up to 8 of a target's sources into one file): the shared headers
# (Eigen, Fast DDS, nlohmann/json, Catch2) are compiled once per unity file instead of once per
# source, and the naming check parses the same files (scripts/check_naming.sh says what is left
# to the builds that compile file by file).
# Ninja, not make: it compiles a target's files while the libraries it links are still being
# built, where make starts a target only once those it links are done (with a few large unity
# files per target, that leaves a core waiting). A tree configured earlier with another
# generator is set up anew.
if [ -f "$build/CMakeCache.txt" ] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$build/CMakeCache.txt"; then
  rm -rf "$build"
fi
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASPD_WERROR=ON -DGRASPD_SANITIZE=ON -DCMAKE_UNITY_BUILD=ON
cmake --build "$build" -j2
bash scripts/check_naming.sh "$build"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" -j2 --output-on-failure
