#!/usr/bin/env bash
# Paper Fig. 12 the paper's way (issue 13 item 2), three steps, everything under nice:
#   1. mean mission time of AHA without faults per density (seeds 101..103)      -> mission_time.yaml
#   2. (tau, c_max) tuned jointly on a 4x4 grid under silent faults per density (seeds 1..3) -> by_density.yaml
#   3. final runs (seeds 11..15): no faults; silent and visible failures with AHA, and with AHA + tuned CA
#      -> fig12_table.md
#   HW=build/highways JOBS=2 scenarios/paper/fig12_paper.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HW=${HW:-build/highways}
JOBS=${JOBS:-2}
OUT=${OUT:-assets/results/fig12}
P=scenarios/paper
mkdir -p "$OUT"
if [ ! -f "$OUT/mission_time.yaml" ]; then
  nice "$HW" sweep $P/fig12_mission_time_sweep.yaml --out "$OUT/mission_time" --jobs "$JOBS" --quiet
  python3 $P/fig12_analysis.py mission-time "$OUT/mission_time/results.csv" "$OUT/mission_time.yaml"
fi
if [ ! -f "$OUT/by_density.yaml" ]; then
  nice "$HW" sweep $P/fig12_ca_tune_sweep.yaml --out "$OUT/ca_tune" --jobs "$JOBS" --quiet
  python3 $P/fig12_analysis.py tune "$OUT/ca_tune/results.csv" "$OUT/mission_time.yaml" "$OUT/by_density.yaml" \
    > "$OUT/ca_tune.md"
fi
nice "$HW" sweep $P/fig12_paper_nofault_sweep.yaml --out "$OUT/nofault" --jobs "$JOBS" --quiet --resume
nice "$HW" sweep $P/fig12_paper_sweep.yaml --out "$OUT/faults" --jobs "$JOBS" --quiet --resume
nice "$HW" sweep $P/fig12_paper_ca_sweep.yaml --out "$OUT/faults_ca" --jobs "$JOBS" --quiet --resume
python3 $P/fig12_analysis.py table "$OUT/nofault/results.csv" "$OUT/faults/results.csv" "$OUT/faults_ca/results.csv" \
  "$OUT/by_density.yaml" > "$OUT/fig12_table.md"
cat "$OUT/fig12_table.md"
