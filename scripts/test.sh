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
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASPD_WERROR=ON -DGRASPD_SANITIZE=ON
cmake --build "$build" -j2
bash scripts/check_naming.sh "$build"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build" -j2 --output-on-failure
