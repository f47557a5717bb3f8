#!/usr/bin/env bash
# Issue 15 item 5: the two warehouse sweeps of docs/warehouse.md ("Warehouse sweep"), one after the other under
# nice with --jobs 2, then their tables. Each output directory keeps results.csv without the bulky stalls and
# timeline columns (the per-run JSON files are dropped), summary.csv, the plots and table.md.
#   HW=build/highways scenarios/warehouse/warehouse_sweeps.sh [unit_time|dynamics ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
HW=${HW:-build/highways}
OUT=${OUT:-assets/results/warehouse}
JOBS=${JOBS:-2}
which=("$@")
[ ${#which[@]} -eq 0 ] && which=(unit_time dynamics)
for w in "${which[@]}"; do
  case $w in
    unit_time) sweep=scenarios/warehouse/kiva_unit_time_sweep.yaml ;;
    dynamics) sweep=scenarios/warehouse/kiva_dynamics_sweep.yaml ;;
    *) echo "unknown sweep '$w' (unit_time, dynamics)" >&2; exit 2 ;;
  esac
  nice "$HW" sweep "$sweep" --out "$OUT/$w" --jobs "$JOBS" --quiet
  python3 scenarios/warehouse/warehouse_table.py "$OUT/$w/results.csv" > "$OUT/$w/table.md"
  python3 - "$OUT/$w/results.csv" <<'PY'
import csv, sys
csv.field_size_limit(sys.maxsize)
p = sys.argv[1]
rows = list(csv.DictReader(open(p)))
cols = [c for c in rows[0].keys() if c not in ("stalls", "timeline")]
with open(p, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
    w.writeheader()
    w.writerows(rows)
PY
  rm -rf "$OUT/$w/runs"
  cat "$OUT/$w/table.md"
done
