#!/usr/bin/env python3
"""C8: one least-squares fit over the rows of several `highways bench` series (when a series was run in pieces,
e.g. the 200x200 point in its own process so that a late cut does not lose the rest).

  python3 scenarios/paper/c8_fit.py OUT_DIR BENCH_SERIES.csv [BENCH_SERIES.csv ...]

Writes OUT_DIR/scaling.md (per series: the points, then the exponent of CPU per simulated second in vehicles,
the least-squares slope of ln(cost) on ln(vehicles), with its 95 % interval t(0.975, n-2) * se, and R^2, as
`highways bench` computes it; statistics.md "Fits") and OUT_DIR/scaling.png (log-log, points and fitted lines;
needs gnuplot). Rows with an error or no cpu_per_sim_s are skipped.
"""
import csv
import math
import os
import subprocess
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ci95 import t975  # noqa: E402


def fit(points):
    xs = [math.log(v) for v, _ in points]
    ys = [math.log(c) for _, c in points]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    slope = sxy / sxx
    icpt = my - slope * mx
    ssr = sum((y - icpt - slope * x) ** 2 for x, y in zip(xs, ys))
    syy = sum((y - my) ** 2 for y in ys)
    r2 = 1 - ssr / syy if syy > 0 else float("nan")
    if n < 3:
        return slope, icpt, float("nan"), r2
    se = math.sqrt(ssr / (n - 2) / sxx)
    return slope, icpt, t975(n - 2) * se, r2


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    out = sys.argv[1]
    series = defaultdict(dict)  # label -> vehicles -> row
    for path in sys.argv[2:]:
        for r in csv.DictReader(open(path, newline="")):
            if r.get("error") or not r.get("cpu_per_sim_s"):
                continue
            kind = r.get("series") or "grid"
            label = (f"fixed density {float(r['density']):.2f}" if kind == "grid"
                     else f"fixed grid {r['grid']}x{r['grid']}")
            series[(r["planner"], label)][int(r["vehicles"])] = r
    os.makedirs(out, exist_ok=True)
    md = ["| planner | series | grid | vehicles | density | CPU s per simulated s after warm-up | missions after "
          "warm-up | avg_speed (whole run) | warm-up s | simulated s |", "|---|---|---|---|---|---|---|---|---|---|"]
    fits = []
    for (planner, label), rows in sorted(series.items()):
        for v in sorted(rows):
            r = rows[v]
            g = int(r["grid"])
            md.append(f"| {planner} | {label} | {g}x{g} | {v} | {v / (g * g):.2f} | {float(r['cpu_per_sim_s']):.4g} | "
                      f"{r['missions_after_warmup']} | {float(r['avg_speed']):.3f} | {float(r['warmup_s']):.0f} | "
                      f"{float(r['sim_time_s']):.0f} |")
        pts = [(v, float(rows[v]["cpu_per_sim_s"])) for v in sorted(rows)]
        if len(pts) >= 2:
            fits.append((planner, label, pts) + fit(pts))
    md += ["", "Least squares of ln(CPU per simulated s) on ln(vehicles), 95 % interval t(0.975, n−2)·se:", "",
           "| planner | series | points | vehicles | exponent | 95 % CI | R² |", "|---|---|---|---|---|---|---|"]
    for planner, label, pts, slope, _, half, r2 in fits:
        ci = "–" if math.isnan(half) else f"± {half:.3f}"
        md.append(f"| {planner} | {label} | {len(pts)} | {pts[0][0]}–{pts[-1][0]} | **{slope:.3f}** | {ci} | "
                  f"{r2:.4f} |")
    with open(os.path.join(out, "scaling.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))
    # Plot: points and fitted lines, log-log.
    data, plots = [], []
    for i, (planner, label, pts, slope, icpt, half, _) in enumerate(fits):
        dat = os.path.join(out, f"scaling_{i}.dat")
        with open(dat, "w") as f:
            f.write("".join(f"{v} {c}\n" for v, c in pts))
        data.append(dat)
        ci = "" if math.isnan(half) else f" ± {half:.2f}"
        plots.append(f"'{dat}' using 1:2 with points pt 7 ps 1.2 lc {i + 1} title '{planner}, {label}'")
        plots.append(f"exp({icpt!r})*x**{slope!r} with lines lc {i + 1} title 'fit: exponent {slope:.2f}{ci}'")
    if not plots:
        return
    gp = "\n".join([
        "set terminal pngcairo size 900,600", f"set output '{os.path.join(out, 'scaling.png')}'",
        "set logscale xy", "set xlabel 'vehicles'", "set ylabel 'CPU s per simulated s (after warm-up)'",
        "set key top left", "set grid", "set format x '%g'", "set format y '%g'", "plot " + ", ".join(plots)])
    try:
        subprocess.run(["gnuplot"], input=gp, text=True, check=True)
    finally:
        for d in data:
            os.remove(d)


if __name__ == "__main__":
    main()
