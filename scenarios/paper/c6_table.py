#!/usr/bin/env python3
"""C6 table from a finished (or partial) c6_sweep sweep: mean ± 95 % CI of avg_speed per (delta_h, delta_s) at each
t-hat, the optimum, and paired per-seed differences of the optimum against the other cells (statistics.md).
  python3 scenarios/paper/c6_table.py assets/results/c6/results.csv > assets/results/c6/c6_table.md"""
import csv, os, sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ci95 import ci as ci95  # noqa: E402


def ci(xs):
    m, h, n = ci95(xs)
    return n, m, h

rows = [r for r in csv.DictReader(open(sys.argv[1])) if not r.get("error")]
data = defaultdict(dict)  # (that, dh, ds) -> seed -> speed
for r in rows:
    key = (float(r["sweep.planner.aha.replan_after"]), float(r["sweep.planner.aha.delta_h"]), float(r["sweep.planner.aha.delta_s"]))
    data[key][r["sweep.seed"]] = float(r["avg_speed"])
fmt = lambda v: f"{v:g}"
for that in sorted({k[0] for k in data}):
    cells = {k[1:]: v for k, v in data.items() if k[0] == that}
    dhs = sorted({k[0] for k in cells}); dss = sorted({k[1] for k in cells})
    print(f"### t̂ = {fmt(that)} s: avg_speed (cells/s), mean ± 95 % CI over seeds (n per cell)\n")
    print("| δ_s \\ δ_h | " + " | ".join(fmt(h) for h in dhs) + " |")
    print("|---|" + "---|" * len(dhs))
    for ds in dss:
        line = []
        for dh in dhs:
            if (dh, ds) in cells:
                n, m, h = ci(list(cells[(dh, ds)].values()))
                line.append(f"{m:.4f} ± {h:.4f} (n={n})")
            else:
                line.append("–")
        print(f"| **{fmt(ds)}** | " + " | ".join(line) + " |")
    best = max(cells, key=lambda k: sum(cells[k].values()) / len(cells[k]))
    print(f"\nOptimum: δ_h = {fmt(best[0])}, δ_s = {fmt(best[1])} "
          f"({'δ_h > δ_s' if best[0] > best[1] else 'δ_h = δ_s' if best[0] == best[1] else 'δ_h < δ_s'}).\n")
    print("Paired per-seed difference optimum − cell (mean ± 95 % CI); *significant* = the interval excludes 0:\n")
    print("| δ_h | δ_s | n | optimum − cell | significant |\n|---|---|---|---|---|")
    for k in sorted(cells):
        if k == best:
            continue
        seeds = sorted(set(cells[k]) & set(cells[best]))
        if len(seeds) < 2:
            continue
        n, m, h = ci([cells[best][s] - cells[k][s] for s in seeds])
        sig = "yes" if (m - h > 0 or m + h < 0) else "no"
        print(f"| {fmt(k[0])} | {fmt(k[1])} | {n} | {m:+.4f} ± {h:.4f} | {sig} |")
    # The question of C6: is the best cell with delta_h > delta_s better than the best with delta_h <= delta_s?
    above = [k for k in cells if k[0] > k[1]]; below = [k for k in cells if k[0] <= k[1]]
    if above and below:
        mean = lambda k: sum(cells[k].values()) / len(cells[k])
        a = max(above, key=mean); b = max(below, key=mean)
        seeds = sorted(set(cells[a]) & set(cells[b]))
        n, m, h = ci([cells[a][s] - cells[b][s] for s in seeds])
        print(f"\nBest with δ_h > δ_s: ({fmt(a[0])}, {fmt(a[1])}); best with δ_h ≤ δ_s: ({fmt(b[0])}, {fmt(b[1])}); "
              f"paired difference {m:+.4f} ± {h:.4f} cells/s (n = {n}): "
              f"{'significant' if (m - h > 0 or m + h < 0) else 'not significant'}.\n")
