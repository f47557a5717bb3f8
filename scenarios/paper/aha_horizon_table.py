#!/usr/bin/env python3
"""Table of scenarios/paper/aha_horizon_sweep.yaml: AHA's average speed with horizon 20 s, and the differences of
15 s and 10 s paired by seed (mean +- 95 % Student-t half-width, n = seeds), mean plan() time per call, and the
CPU time of each horizon relative to 20 s (sums over the seeds).
  python3 scenarios/paper/aha_horizon_table.py RESULTS_CSV > table.md"""
import csv
import math
import statistics as st
import sys

T975 = {2: 12.706205, 3: 4.302653, 4: 3.182446, 5: 2.776445, 10: 2.262157}


def ci(xs):
    """Mean and 95 % half-width of xs."""
    n = len(xs)
    half = T975[n] * st.stdev(xs) / math.sqrt(n) if n > 1 else float("nan")
    return st.mean(xs), half


def main():
    csv.field_size_limit(1 << 30)
    rows = list(csv.DictReader(open(sys.argv[1])))
    by = {(float(r["sweep.planner.aha.horizon"]), int(r["sweep.vehicles"]), int(r["sweep.seed"])): r for r in rows}
    seeds = sorted({k[2] for k in by})
    sizes = sorted({k[1] for k in by})
    print("| vehicles | avg_speed, horizon 20 s | 15 s − 20 s, paired | 10 s − 20 s, paired "
          "| plan() µs per call, 20 / 15 / 10 s | CPU 15 s / 20 s | CPU 10 s / 20 s |")
    print("|---|---|---|---|---|---|---|")
    for v in sizes:
        get = lambda h, s, key: float(by[(h, v, s)][key])
        cells = [str(v), "%.3f ± %.3f" % ci([get(20, s, "avg_speed") for s in seeds])]
        for h in (15, 10):
            cells.append("%+.4f ± %.4f" % ci([get(h, s, "avg_speed") - get(20, s, "avg_speed") for s in seeds]))
        cells.append(" / ".join("%.0f" % st.mean(get(h, s, "plan_time_mean_us") for s in seeds) for h in (20, 15, 10)))
        for h in (15, 10):
            cells.append("%.3f" % (sum(get(h, s, "cpu_time_s") for s in seeds) / sum(get(20, s, "cpu_time_s") for s in seeds)))
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
