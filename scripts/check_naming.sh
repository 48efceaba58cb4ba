#!/usr/bin/env bash
# Checks the naming convention of .clang-tidy on graspd's own files (libraries, tools, tests,
# benchmarks; not the build's generated files), with the compile commands of a configured
# build: scripts/check_naming.sh [BUILD_DIR] (default build/test). Exits non-zero when a file
# breaks the convention, printing where and what.
#
# In a unity build (scripts/test.sh's) clang-tidy parses the unity files, each a target's
# sources #included together, and reports on the sources as on headers (HeaderFilterRegex):
# 165 s instead of 308 s for every source parsed alone. That a source also compiles alone is
# left to the builds that compile file by file (the ThreadSanitizer build of the daemon, the
# drivers, the mock world and the planner; demo.sh's graspd, graspctl and mock_world).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/test}
if [ ! -f "$build/compile_commands.json" ]; then
  echo "check_naming: $build/compile_commands.json is missing; configure the build first" >&2
  exit 2
fi
root=$(pwd)
build_dir=$(cd "$build" && pwd)
# clang-tidy 19: 14's naming check spent 2.6 s of each file's 8 s on the declarations of the
# system headers (Eigen, Catch2, Fast DDS), 19's 0.4 s.
# tests/build/rt_probe_planner_header.cpp is meant not to compile (the build test proves it).
# -Wno-unknown-warning-option: g++ flags clang does not know (tests/CMakeLists.txt sets one).
# -Wno-deprecated-declarations: libstdc++ 12's std::stable_sort calls get_temporary_buffer,
# which C++20 deprecates, and clang 19 reports it at our calls; g++'s -Werror build still fails
# on a deprecated call of our own.
files="^(?!.*rt_probe_planner_header)($build_dir/.*/Unity/unity_|$root/(planner_core|rt|drivers|mocks|daemon|tools|tests|bench)/)"
run-clang-tidy-19 -clang-tidy-binary clang-tidy-19 -p "$build" -j 2 -quiet \
  -extra-arg=-Wno-unknown-warning-option -extra-arg=-Wno-deprecated-declarations "$files" \
  > "$build/clang-tidy-naming.log" 2>&1 || {
  grep -E 'error:|warning:' "$build/clang-tidy-naming.log" | sort -u >&2
  echo "check_naming: the naming convention of .clang-tidy is broken (full log: $build/clang-tidy-naming.log)" >&2
  exit 1
}
echo "check_naming: every project file follows the naming convention of .clang-tidy"
