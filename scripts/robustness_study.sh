#!/usr/bin/env bash
# The robustness study of docs/robustness.md: plans the seed cylinder (config/scenarios/
# seed_cylinder.yaml) with optimiser seeds 1..N, and for each runs `graspctl robustness`
# (10 000 samples, joint errors uniform in ±E°, μ in [0.2, 0.3]) on the two-stage plan, on what
# stage 1 alone answers and on the naive closing posture. Prints a Markdown table.
#   usage: scripts/robustness_study.sh [GRASPCTL] [SEEDS] [JOINT_ERROR_DEG] [OBJECTIVE]
# OBJECTIVE is optimizer.objective of stage 2: compatibility (the seed's, default) or margin.
# Needs python3 (to read the JSON). Deterministic: the same arguments give the same table.
set -euo pipefail
cd "$(dirname "$0")/.."
graspctl=${1:-build/release/tools/graspctl/graspctl}
seeds=${2:-10}
error=${3:-1.5}
objective=${4:-compatibility}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| seed | plan | D' | P(fc) two-stage | P(fc) stage 1 alone | P(fc) closing | median d_Q two-stage | median d_Q stage 1 |"
echo "|---|---|---|---|---|---|---|---|"
for seed in $(seq 1 "$seeds"); do
  sed -e "s/^  seed: [0-9]*/  seed: $seed\n  objective: $objective/" -e "s#\.\./hands/#$PWD/config/hands/#" \
    config/scenarios/seed_cylinder.yaml > "$work/request.yaml"
  "$graspctl" plan "$work/request.yaml" > "$work/plan.json" || true
  "$graspctl" robustness --joint-error-deg "$error" "$work/request.yaml" > "$work/mc.json"
  python3 - "$seed" "$work/plan.json" "$work/mc.json" <<'PY'
import json, sys
seed, plan, mc = sys.argv[1], json.load(open(sys.argv[2])), json.load(open(sys.argv[3]))
p = mc["postures"]
two = p.get("stage2")
def prob(e): return "%.4f" % e["probability_force_closed"] if e else "–"
def med(e): return "%.4f" % e["q_distance"]["median"] if e else "–"
print("| %s | %s | %.4f | %s | %s | %s | %s | %s |" % (
    seed, "feasible" if plan["feasible"] else "no: " + str(plan["failed_constraint"]),
    plan["d_prime"], prob(two), prob(p["stage1_only"]), prob(p["closing"]), med(two),
    med(p["stage1_only"])))
PY
done
