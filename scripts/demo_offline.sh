#!/usr/bin/env bash
# The offline commands: plan the seed's robust task grasp of the cylinder (two-stage posture
# optimisation, with a drawing), check its robustness by Monte Carlo, analyse the seed's
# cylinder grasp, and compute robust holding forces for the seed's posture of Fig. 7.6.
# Installs its own dependencies first (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
build=build/release
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGRASPD_BUILD_TESTS=OFF -DGRASPD_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target graspctl >/dev/null
graspctl="$build/tools/graspctl/graspctl"

task=config/scenarios/seed_cylinder_task.yaml
echo "graspctl plan --table --svg $build/seed_cylinder_task.svg $task"
"$graspctl" plan --table --svg "$build/seed_cylinder_task.svg" "$task"

scenario=config/scenarios/seed_cylinder.yaml
echo
echo "graspctl robustness --table $scenario"
"$graspctl" robustness --table "$scenario"

grasp=config/grasps/seed_cylinder_five_finger.json
echo
echo "graspctl analyze $grasp"
# --no-wrenches leaves out the 40 primitive wrenches; the demo shows the measures.
"$graspctl" analyze --no-wrenches "$grasp"

problem=config/forces/seed_posture_fig7_6.json
echo
echo "graspctl forces --table $problem"
"$graspctl" forces --table "$problem"
