#!/usr/bin/env bash
# The main job, for now: analyse the seed's cylinder grasp with graspctl, then compute robust
# holding forces for the seed's posture of Fig. 7.6, and print both results.
# Installs its own dependencies first (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
build=build/release
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRASPD_BUILD_TESTS=OFF -DGRASPD_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target graspctl >/dev/null
grasp=config/grasps/seed_cylinder_five_finger.json
echo "graspctl analyze $grasp"
# --no-wrenches leaves out the 40 primitive wrenches; the demo shows the measures.
"$build/tools/graspctl/graspctl" analyze --no-wrenches "$grasp"

problem=config/forces/seed_posture_fig7_6.json
echo
echo "graspctl forces --table $problem"
"$build/tools/graspctl/graspctl" forces --table "$problem"
