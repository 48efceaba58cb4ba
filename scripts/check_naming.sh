#!/usr/bin/env bash
# Checks the naming convention of .clang-tidy on graspd's own files (libraries, tools, tests,
# benchmarks; not the build's generated files), with the compile commands of a configured
# build: scripts/check_naming.sh [BUILD_DIR] (default build/test). Exits non-zero on the first
# file that breaks the convention, printing where and what.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/test}
if [ ! -f "$build/compile_commands.json" ]; then
  echo "check_naming: $build/compile_commands.json is missing; configure the build first" >&2
  exit 2
fi
root=$(pwd)
# tests/build/rt_probe_planner_header.cpp is meant not to compile (the build test proves it).
# -Wno-unknown-warning-option: g++ flags clang does not know (tests/CMakeLists.txt sets one).
run-clang-tidy -p "$build" -j 2 -quiet -extra-arg=-Wno-unknown-warning-option \
  "^$root/(planner_core|rt|drivers|mocks|daemon|tools|tests|bench)/(?!.*rt_probe_planner_header)" \
  > "$build/clang-tidy-naming.log" 2>&1 || {
  grep -E 'error:|warning:' "$build/clang-tidy-naming.log" | sort -u >&2
  echo "check_naming: the naming convention of .clang-tidy is broken (full log: $build/clang-tidy-naming.log)" >&2
  exit 1
}
echo "check_naming: every project file follows the naming convention of .clang-tidy"
