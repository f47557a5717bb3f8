#!/usr/bin/env bash
# Issue 13 experiments C6 and C8 as run for docs/results.md ("Issue 13: intervals, C6 and C8 in steady state"),
# re-run on 17 Dec 2026 with the planners of main 7e04b33; everything under nice, at most two processes at once
# (C6 beside the Fig. 11 final runs, then the C8 pieces two at a time).
#   HW=build/highways scenarios/paper/issue13_experiments.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
HW=${HW:-build/highways}
OUT=${OUT:-assets/results}
mkdir -p "$OUT"
BENCH=(nice "$HW" bench --scenario scenarios/paper/table2_bench.yaml --planners aha --dynamics ideal --no-table)
# C6: (delta_h, delta_s) grid at density 0.25, delta_block = 10, t-hat 0.1 and 2, seeds 11..20 (320 runs).
nice "$HW" sweep scenarios/paper/c6_sweep.yaml --out "$OUT/c6" --jobs 1 --quiet
python3 scenarios/paper/c6_table.py "$OUT/c6/results.csv" > "$OUT/c6/c6_table.md"
# C8 on a fixed 100x100 grid: CPU per simulated second over [200 s, 500 s] (two mean mission times of warm-up).
"${BENCH[@]}" --series-grids '' --series-vehicles 500,1000,2000,3500 --series-vehicles-grid 100 \
  --series-duration 500 --series-warmup 200 --out "$OUT/c8_fleet"
# C8 at density 0.25: CPU per simulated second over [300 s, 600 s] (a 300 s warm-up is two mean mission times up
# to 160x160), grids 20..120 in one process and 160 in a second one beside it.
"${BENCH[@]}" --series-grids 20,40,60,80,100,120 --series-duration 600 --series-warmup 300 --out "$OUT/c8_grid"
"${BENCH[@]}" --series-grids 160 --series-duration 600 --series-warmup 300 --out "$OUT/c8_grid160"
# 200x200 in a third process (session 5, same frozen binary of main 7e04b33); 5000 on 100x100 in session 6
# (frozen binary of main 813de12, torus plans identical; 2198 s wall, 529 s CPU):
"${BENCH[@]}" --series-grids 200 --series-duration 650 --series-warmup 350 --out "$OUT/c8_grid200"
"${BENCH[@]}" --series-grids '' --series-vehicles 5000 --series-vehicles-grid 100 --series-duration 500 \
  --series-warmup 200 --out "$OUT/c8_fleet5000"
# One fit per series over every piece that was run (points, exponent with its 95 % interval, log-log plot):
python3 scenarios/paper/c8_fit.py "$OUT/c8" "$OUT"/c8_grid*/bench_series.csv "$OUT"/c8_fleet*/bench_series.csv
