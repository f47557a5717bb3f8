#!/usr/bin/env bash
# Paper Table 1: tune every planner at density 0.25 on 20x20 after 200 s (scenarios/paper/fig11_base.yaml).
# Stage A (congestion avoidance off): re-plan time and the planner's own conflict costs.
# Stage B (congestion avoidance on, stage-A values applied): the congestion time constant and cost.
# Writes assets/results/tune_<planner>.yaml/.md (stage A) and tune_<planner>_ca.yaml/.md (stage B).
#   HW=build/highways SEEDS=3 PASSES=1 REFINE=2 scenarios/paper/table1_tune.sh   (PLANNERS="aha" for one)
set -euo pipefail
cd "$(dirname "$0")/../.."
HW=${HW:-build/highways}
SEEDS=${SEEDS:-3}
PASSES=${PASSES:-1}
REFINE=${REFINE:-2}
OUT=${OUT:-assets/results}
BASE=scenarios/paper/fig11_base.yaml
mkdir -p "$OUT"
declare -A PARAMS=(
  [myopic]=replan_after,delta
  [rba]=replan_after,delta,horizon
  [fha]=replan_after,delta,horizon
  [aha]=replan_after,delta_h,delta_s,delta_0
)
for p in ${PLANNERS:-myopic rba fha aha}; do
  "$HW" tune "$BASE" --planner "$p" --params "${PARAMS[$p]}" --seeds "$SEEDS" --passes "$PASSES" \
    --refinements "$REFINE" --set planner.congestion.enabled=false --out "$OUT/tune_$p.yaml"
  "$HW" tune "$BASE" --planner "$p" --include "$OUT/tune_$p.yaml" --params congestion.tau,congestion.c_max \
    --seeds "$SEEDS" --passes "$PASSES" --refinements "$REFINE" --set planner.congestion.enabled=true --out "$OUT/tune_${p}_ca.yaml"
done
