#!/usr/bin/env bash
# Configures, builds and runs the sanitizer build of tests/sanitizers/ with clang.
#   run_sanitizer_build.sh tsan BUILD_DIR            the ThreadSanitizer stress tests
#   run_sanitizer_build.sh fuzz BUILD_DIR SECONDS    each libFuzzer target for SECONDS
set -euo pipefail
mode=$1 build=$2 seconds=${3:-20}
source_dir="$(cd "$(dirname "$0")" && pwd)"
cmake -S "$source_dir" -B "$build" -DGRASPD_SANITIZER_MODE="$mode" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j2
if [ "$mode" = tsan ]; then
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" "$build/tsan_lock_free_buffers"
  exit
fi
status=0
for target in fuzz_tactile_stream fuzz_arm_stream fuzz_can_frames; do
  corpus="$build/corpus/$target"
  log="$build/$target.log"
  mkdir -p "$corpus"
  # Leak checking is off: the targets keep static decoders on purpose.
  if ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 "$build/$target" -max_total_time="$seconds" -rss_limit_mb=2048 \
       -dict="$source_dir/wire.dict" -print_final_stats=1 -artifact_prefix="$build/$target-" "$corpus" > "$log" 2>&1; then
    echo "$target: ${seconds} s, $(grep -m1 -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}') inputs, no crash"
  else
    echo "$target: FAILED (crash, leak, timeout or out-of-memory; the input is saved as $build/$target-*)"
    tail -40 "$log"
    status=1
  fi
done
exit $status
