#!/usr/bin/env bash
# Issue 15 item 3: FHA on kiva_33x46 in unit time, 100 and 200 vehicles, 1000 s, seeds 11-13 (not used for
# tuning the lane rule, which was chosen on seeds 1-3): throughput, throughput_window and missions over time, for
# the lanes FHA uses now (HW) and, if HW_BEFORE is set, for a binary with the old parity lanes.
#   HW=build/highways [HW_BEFORE=old/highways] scenarios/warehouse/fha_lanes_timeline.sh
# Writes OUT (default assets/results/warehouse/fha_lanes): runs/LABEL_V_S.json (timeline only), summary.md,
# missions.csv (t, one column per run) and missions.png (gnuplot).
set -euo pipefail
cd "$(dirname "$0")/../.."
HW=${HW:-build/highways}
OUT=${OUT:-assets/results/warehouse/fha_lanes}
mkdir -p "$OUT/runs"
labels=(aisles)
[ -n "${HW_BEFORE:-}" ] && labels+=(parity)
for label in "${labels[@]}"; do
  bin=$HW; [ "$label" = parity ] && bin=$HW_BEFORE
  for v in 100 200; do
    for s in 11 12 13; do
      nice "$bin" run scenarios/warehouse/kiva_33x46_unit_time.yaml --planner fha --vehicles $v --seed $s \
        --duration 1000 --quiet --json "$OUT/runs/${label}_${v}_${s}.json" > /dev/null 2>&1
    done
  done
done
python3 - "$OUT" <<'PY'
import json, glob, os, sys, math
out = sys.argv[1]
runs = {}
for f in sorted(glob.glob(os.path.join(out, "runs", "*.json"))):
    j = json.load(open(f))
    name = os.path.basename(f)[:-5]
    runs[name] = j
    # keep only what the figure needs
    json.dump({k: j[k] for k in ("planner", "vehicles", "seed", "sim_time_s", "throughput", "throughput_window",
                                  "missions_completed", "missions_by_vehicle", "stalls_open", "failed_plans",
                                  "safety", "timeline")}, open(f, "w"), indent=1)
T = {2: 4.303}
def ci(xs):
    n = len(xs); m = sum(xs) / n
    if n < 2: return m, float("nan")
    s = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, T.get(n - 1, 2.0) * s / math.sqrt(n)
with open(os.path.join(out, "summary.md"), "w") as md:
    md.write("| lanes | vehicles | seed 11 / 12 / 13: throughput, throughput_window (missions/s) | mean throughput ± 95 % CI (n = 3) | mean throughput_window ± 95 % CI | open stalls at 1000 s | fewest missions of a vehicle |\n|---|---|---|---|---|---|---|\n")
    for label in ("aisles", "parity"):
        for v in (100, 200):
            rs = [runs[k] for k in sorted(runs) if k.startswith(f"{label}_{v}_")]
            if not rs: continue
            per = " / ".join(f"{r['throughput']:.3f}, {r['throughput_window']:.3f}" for r in rs)
            m1, h1 = ci([r["throughput"] for r in rs]); m2, h2 = ci([r["throughput_window"] for r in rs])
            md.write(f"| {label} | {v} | {per} | {m1:.3f} ± {h1:.3f} | {m2:.3f} ± {h2:.3f} | "
                     f"{' / '.join(str(r['stalls_open']) for r in rs)} | {' / '.join(str(r['missions_by_vehicle']['min']) for r in rs)} |\n")
names = sorted(runs)
with open(os.path.join(out, "missions.csv"), "w") as c:
    c.write("t," + ",".join(names) + "\n")
    tl = {n: runs[n]["timeline"] for n in names}
    for k in range(len(tl[names[0]])):
        c.write(f"{tl[names[0]][k]['t']:g}," + ",".join(str(tl[n][k]["missions"]) for n in names) + "\n")
PY
if command -v gnuplot > /dev/null; then
  cols=$(head -1 "$OUT/missions.csv" | tr ',' '\n' | tail -n +2 | wc -l)
  gnuplot <<GP
set terminal pngcairo size 900,600 noenhanced
set output "$OUT/missions.png"
set datafile separator ","
set key autotitle columnhead left top
set xlabel "simulated time (s)"
set ylabel "missions completed (cumulative)"
set title "FHA on kiva_33x46, unit time: missions over time (seeds 11-13; LANES_VEHICLES_SEED)"
plot for [k=2:$((cols + 1))] "$OUT/missions.csv" using 1:k with lines lw 2
GP
fi
cat "$OUT/summary.md"
