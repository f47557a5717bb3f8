#!/usr/bin/env bash
# Paper Fig. 11 the paper's way (issue 13 item 3), everything under nice:
#   1. every planner tuned at every density (AHA: replan_after, delta_h, delta_s, delta_block, delta_0; the
#      others: replan_after, delta, and horizon for RBA/FHA), without congestion avoidance, on tuning seeds 1..3,
#      several passes from several starting points (the defaults and STARTS-1 random ones), each search stopping
#      when a pass changes nothing                                      -> $OUT/tune/<planner>_<vehicles>.{yaml,md}
#   2. the tuned values merged into one density-indexed file, applied by the sweep's `by: {vehicles: ...}`
#                                                                         -> $OUT/tuned_by_density.yaml
#   3. final runs on seeds 11..20 (never tuning seeds), tuned against tuned -> $OUT/final/results.csv
#   4. mean and 95 % CI per planner and density, AHA's paired lead over the next planner -> $OUT/fig11_table.md
# Environment: HW (binary), JOBS (parallel runs, default 2), OUT (default assets/results/fig11), VEHICLES
# (default "40 80 120 160 200"), PLANNERS (default "myopic rba fha aha"), STARTS (default 3), PASSES (default 10),
# SEEDS (tuning seeds per point, default 3), DURATION (s per run, default 200), DYNAMICS (default ideal).
#   HW=build/highways JOBS=2 scenarios/paper/fig11_paper.sh
# Steps whose output exists are skipped (delete it to redo); the final sweep resumes.
set -euo pipefail
cd "$(dirname "$0")/../.."
HW=${HW:-build/highways}
JOBS=${JOBS:-2}
OUT=${OUT:-assets/results/fig11}
VEHICLES=${VEHICLES:-40 80 120 160 200}
PLANNERS=${PLANNERS:-myopic rba fha aha}
STARTS=${STARTS:-3}
PASSES=${PASSES:-10}
SEEDS=${SEEDS:-3}
DURATION=${DURATION:-200}
DYNAMICS=${DYNAMICS:-ideal}
P=scenarios/paper
BASE=$P/fig11_base.yaml
declare -A PARAMS=(
  [myopic]=replan_after,delta
  [rba]=replan_after,delta,horizon
  [fha]=replan_after,delta,horizon
  [aha]=replan_after,delta_h,delta_s,delta_block,delta_0
)
mkdir -p "$OUT/tune"
for n in $VEHICLES; do
  for p in $PLANNERS; do
    f="$OUT/tune/${p}_${n}.yaml"
    [ -f "$f" ] && continue
    echo "fig11: tuning $p at $n vehicles" >&2
    nice "$HW" tune "$BASE" --planner "$p" --params "${PARAMS[$p]}" --vehicles "$n" --duration "$DURATION" \
      --dynamics "$DYNAMICS" --seeds "$SEEDS" --starts "$STARTS" --passes "$PASSES" --jobs "$JOBS" \
      --set planner.congestion.enabled=false --quiet --out "$f"
  done
done
python3 $P/fig11_analysis.py merge "$OUT/tune" "$OUT/tuned_by_density.yaml"
vlist=$(echo $VEHICLES | tr ' ' ',')
plist=$(echo $PLANNERS | tr ' ' ',')
base_rel=$(realpath --relative-to="$OUT" "$BASE")
# The sweep file is written next to the results so that its `by:` path and lists match this run.
cat > "$OUT/fig11_final_sweep.yaml" <<YAML
# Written by scenarios/paper/fig11_paper.sh: every planner with its own tuned values at each density.
base: $base_rel
by: {vehicles: tuned_by_density.yaml}
set: {planner: {congestion: {enabled: false}}, dynamics: $DYNAMICS, duration: $DURATION}
sweep:
  planner: [$plist]
  vehicles: [$vlist]
  seed: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
plot:
  x: vehicles
  y: [avg_speed]
YAML
nice "$HW" sweep "$OUT/fig11_final_sweep.yaml" --out "$OUT/final" --jobs "$JOBS" --quiet --resume
python3 $P/fig11_analysis.py table "$OUT/final/results.csv" > "$OUT/fig11_table.md"
cat "$OUT/fig11_table.md"
