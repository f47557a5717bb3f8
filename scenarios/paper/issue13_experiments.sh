#!/usr/bin/env bash
# Issue 13 experiments as run for docs/results.md ("Issue 13: intervals, C6, steady-state C8"), everything under
# nice and at most two processes at once (the sweep with --jobs 1 beside the single-threaded bench).
#   HW=build/highways scenarios/paper/issue13_experiments.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HW=${HW:-build/highways}
OUT=${OUT:-assets/results}
mkdir -p "$OUT"
# C6: (delta_h, delta_s) grid at density 0.25, delta_block = 10, t-hat 0.1 and 2, seeds 11..20 (320 runs).
nice "$HW" sweep scenarios/paper/c6_sweep.yaml --out "$OUT/c6" --jobs 1 --quiet &
# C8 in steady state: CPU per simulated second over [200 s, 500 s] at density 0.25 on grids 20..100.
nice "$HW" bench --scenario scenarios/paper/table2_bench.yaml --planners aha --dynamics ideal --no-table \
  --series-grids 20,40,60,80,100 --series-duration 500 --series-warmup 200 --out "$OUT/c8_grid"
wait
python3 scenarios/paper/c6_table.py "$OUT/c6/results.csv" > "$OUT/c6/c6_table.md"
# C8 on a fixed 100x100 grid (run here for 500, 1000, 2000; 3500 and 5000 did not fit in the session):
nice "$HW" bench --scenario scenarios/paper/table2_bench.yaml --planners aha --dynamics ideal --no-table \
  --series-grids '' --series-vehicles 500,1000,2000 --series-vehicles-grid 100 \
  --series-duration 500 --series-warmup 200 --out "$OUT/c8_fleet"
