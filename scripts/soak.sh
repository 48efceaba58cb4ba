#!/usr/bin/env bash
# Soak and load runs of the main job: the seed goal N times, each in a fresh simulated world with
# a fresh graspd, optionally beside a CPU load (Debian's stress-ng), or one long hold. Reports
# each run's outcome, the loop's worst wake latency and overruns for the goal, and each stream's
# worst gap between two good samples (from the grasp record), then the tally. Exits non-zero
# unless every run succeeded. docs/benchmarks.md records what it measured.
#
#   scripts/soak.sh [--runs N] [--load WORKERS] [--hold SECONDS]
#     --runs N        goals, each with its own world and graspd (default 10)
#     --load WORKERS  stress-ng --cpu WORKERS for the whole series (default: none)
#     --hold SECONDS  instead of the task: lift, hold this long, put back (one long hold)
set -euo pipefail
cd "$(dirname "$0")/.."

runs=10 load=0 hold=0
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --load) load=$2; shift 2 ;;
    --hold) hold=$2; shift 2 ;;
    *) echo "soak: unknown argument $1 (scripts/soak.sh [--runs N] [--load WORKERS] [--hold SECONDS])" >&2; exit 2 ;;
  esac
done

bash scripts/setup.sh
build=build/release
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRASPD_BUILD_TESTS=OFF -DGRASPD_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target graspd graspctl mock_world > "$build/build.log" 2>&1 || { cat "$build/build.log"; exit 1; }
root="$build/soak"
rm -rf "$root" && mkdir -p "$root"

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
if [ "$load" -gt 0 ]; then
  stress-ng --cpu "$load" --timeout 0 --quiet > "$root/stress-ng.log" 2>&1 &
  pids+=($!)
  echo "soak: stress-ng --cpu $load running"
fi

goal_args=(config/scenarios/seed_cylinder_task.yaml --center-of-mass-uncertainty 0.02 --connect-timeout 30)
[ "$hold" -gt 0 ] && goal_args+=(--skip-task --hold-time "$hold")
succeeded=0
for run in $(seq "$runs"); do
  out="$root/run-$run"
  mkdir -p "$out"
  "$build/mocks/mock_world" --config config/sim/mock_world.yaml > "$out/mock_world.log" 2>&1 &
  world=$!
  for _ in $(seq 100); do grep -q '^ready' "$out/mock_world.log" && break; sleep 0.1; done
  "$build/daemon/service/graspd" --config config/sim/graspd.yaml --record-directory "$out" --state-directory "$out" > "$out/graspd.log" 2>&1 &
  daemon=$!
  status=0
  "$build/tools/graspctl/graspctl" goal "${goal_args[@]}" --id "soak-$run" > "$out/goal.log" 2>&1 || status=$?
  kill -TERM "$daemon" 2>/dev/null && wait "$daemon" 2>/dev/null || true
  kill "$world" 2>/dev/null && wait "$world" 2>/dev/null || true
  [ "$status" -eq 0 ] && succeeded=$((succeeded + 1))
  record=$(ls "$out"/grasp-*.json 2>/dev/null | head -1 || true)
  summary=$(python3 - "$record" "$status" <<'PY'
import json, re, sys
record, status = sys.argv[1], sys.argv[2]
if not record:
    print(f"exit {status}, no grasp record"); sys.exit()
r = json.load(open(record))
g = r.get("loop_goal", {})
wake = re.search(r"max=([0-9.]+)us", g.get("wake_latency", ""))
gaps = ", ".join(f"{d['device']} {d.get('worst_gap_s', 0) * 1e3:.1f} ms" for d in r.get("devices", []))
print(f"{r['outcome']}{': ' + r['cause'] if r.get('cause') else ''}; loop wake max {wake.group(1) if wake else '?'} us, "
      f"{g.get('overruns', '?')} overruns, {g.get('missed_deadlines', '?')} missed; worst gaps: {gaps}")
PY
)
  echo "soak: run $run: $summary"
done
grep -h "I/O thread\|scheduling" "$root"/run-1/graspd.log "$root"/run-1/mock_world.log | cut -c1-220 || true
echo "soak: $succeeded of $runs succeeded$([ "$load" -gt 0 ] && echo " beside stress-ng --cpu $load")"
[ "$succeeded" -eq "$runs" ]
