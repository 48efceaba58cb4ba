#!/usr/bin/env bash
# The main job: graspd grasps the seed's cylinder in the simulated world. Starts mock_world and
# graspd (best-effort real time: it says which privileges it lacks), sends the seed's task as a
# goal over DDS with graspctl, which shows it through — the plan (a table like the seed's
# Fig. 7.6), each finger's contact stop, the forces and torques, the task states, the loop's
# timing — then stops both and names the one folder with the plan, its figure, the grasp record
# and the plot of the run. Exits non-zero when the goal did not succeed.
# Installs its own dependencies first (scripts/setup.sh). The offline commands (plan, robustness,
# analyze, forces): scripts/demo_offline.sh.
#   --world penalty|mujoco   the world's physics: the project's penalty world (the default) or
#                            MuJoCo (mock_world --engine; in MuJoCo the seed grasp does not hold
#                            yet: docs/online-control.md, "Two worlds")
set -euo pipefail
cd "$(dirname "$0")/.."
world_engine=penalty
while [ $# -gt 0 ]; do
  case "$1" in
    --world) world_engine="${2:-}"; shift 2 ;;
    *) echo "usage: scripts/demo.sh [--world penalty|mujoco]" >&2; exit 2 ;;
  esac
done
case "$world_engine" in penalty|mujoco) ;; *) echo "demo.sh: --world is penalty or mujoco, not '$world_engine'" >&2; exit 2 ;; esac

bash scripts/setup.sh
build=build/release
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRASPD_BUILD_TESTS=OFF -DGRASPD_BUILD_BENCH=OFF >/dev/null
# The build's output is shown only if it fails (g++ 12 at -O3 prints false -Wrestrict notes
# inside std::string that the warnings-as-errors build of scripts/test.sh does not).
cmake --build "$build" -j2 --target graspd graspctl mock_world > "$build/build.log" 2>&1 || { cat "$build/build.log"; exit 1; }
out="$build/demo"
rm -rf "$out" && mkdir -p "$out"

# The simulated world on the endpoints config/sim/graspd.yaml names; stopped however this ends.
"$build/mocks/mock_world" --config config/sim/mock_world.yaml --engine "$world_engine" > "$out/mock_world.log" 2>&1 &
world=$!
trap 'kill "$world" 2>/dev/null || true; wait "$world" 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  grep -q '^ready' "$out/mock_world.log" && break
  kill -0 "$world" 2>/dev/null || { cat "$out/mock_world.log"; exit 1; }
  sleep 0.1
done
grep -q '^ready' "$out/mock_world.log" || { echo "demo: mock_world did not become ready" >&2; exit 1; }

# graspd as a daemon, its goals over DDS (domain 0, shared memory and loopback only).
"$build/daemon/service/graspd" --config config/sim/graspd.yaml --record-directory "$out" --state-directory "$out" > "$out/graspd.log" 2>&1 &
daemon=$!
trap 'kill "$daemon" 2>/dev/null || true; wait "$daemon" 2>/dev/null || true
      kill "$world" 2>/dev/null || true; wait "$world" 2>/dev/null || true' EXIT

# The seed's experiment as a goal: the 100 g cylinder of liquid turned about its axis through the
# task states. Its 3 cm centre-of-mass box shapes the plan; the held grasp's force problem asks
# for 2 cm, which this hand holds in every state (at 3 cm the force LP names the thumb's distal
# torque limit at 30°).
task=config/scenarios/seed_cylinder_task.yaml
echo "graspctl goal $task --center-of-mass-uncertainty 0.02 --output $out"
status=0
"$build/tools/graspctl/graspctl" goal "$task" --id seed-cylinder --center-of-mass-uncertainty 0.02 \
  --connect-timeout 30 --output "$out" || status=$?

# A clean stop: graspd holds the hand, stops the arm and closes its drivers on SIGTERM.
kill -TERM "$daemon" && wait "$daemon" || true
echo
echo "graspd said:"
grep -E "warn|error|real time|ready|finished" "$out/graspd.log" | cut -c1-200 || true
echo
echo "demo: everything is in $out — plan.txt and plan.svg (the plan), run.svg (the plot of the run),"
echo "      grasp-*.json (the grasp record), run.jsonl (every message), graspd.log, mock_world.log"
exit "$status"
