#!/usr/bin/env python3
"""Markdown table of a finished (or partial) warehouse sweep (kiva_unit_time_sweep / kiva_dynamics_sweep): per
planner and fleet size, n runs, mean ± 95 % CI (t-based, docs/../shared statistics conventions) of throughput and
throughput_window (missions/s), open stalls at the end (mean, max), the fewest missions of any vehicle (mean),
mean plan() time (µs) and the I1-I3 violation total.
  python3 scenarios/warehouse/warehouse_table.py assets/results/warehouse/unit_time/results.csv"""
import csv, math, sys
from collections import defaultdict

# t(0.975, dof) for dof 1..30
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
        2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def ci(xs):
    n = len(xs)
    m = sum(xs) / n
    if n < 2:
        return m, float("nan")
    s = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, T975[min(n - 1, 30) - 1] * s / math.sqrt(n)


def fmt_ci(xs):
    m, h = ci(xs)
    return f"{m:.3f} ± {h:.3f}" if h == h else f"{m:.3f}"


rows = [r for r in csv.DictReader(open(sys.argv[1])) if not r.get("error")]
# One line per combination of the swept keys other than vehicles and seed (planner, dynamics, lane_cost, ...).
group_cols = [c for c in (rows[0].keys() if rows else []) if c.startswith("sweep.") and c not in ("sweep.vehicles", "sweep.seed")]
if not group_cols:
    group_cols = ["planner"]
label = lambda r: ", ".join(f"{c.removeprefix('sweep.')}={r[c]}" if c.startswith("sweep.") and c != "sweep.planner" else r[c]
                            for c in group_cols)


def oldest_open(r):
    """Age at the end of the run of the oldest stall still open, s (0 if none; '' if the stalls column is gone)."""
    if not r.get("stalls"):
        return None
    import json
    end = float(r["sim_time_s"])
    ages = [end - e["detected_s"] for e in json.loads(r["stalls"]) if e.get("cleared_s") is None or e["cleared_s"] < 0]
    return max(ages, default=0.0)


order = []
cells = defaultdict(list)
for r in rows:
    key = (label(r), int(r["sweep.vehicles"]))
    if key[0] not in order:
        order.append(key[0])
    cells[key].append(r)
print("| run | vehicles | n | throughput (missions/s) | throughput_window (missions/s) | open stalls at end: mean (max) "
      "| oldest open stall at end (s, max) | fewest missions of a vehicle (mean) | plan() mean (µs CPU) "
      "| I1-I3 violations | contacts |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for p in order:
    for v in sorted(k[1] for k in cells if k[0] == p):
        rs = cells[(p, v)]
        f = lambda col: [float(r[col]) for r in rs]
        viol = sum(int(float(r[c])) for r in rs for c in
                   ("safety.reservation_overlaps", "safety.footprint_outside", "safety.cannot_stop"))
        contacts = sum(int(float(r.get(c) or 0)) for r in rs for c in ("safety.vehicle_contacts", "safety.obstacle_contacts"))
        so = f("stalls_open")
        ages = [a for a in (oldest_open(r) for r in rs) if a is not None]
        age = f"{max(ages):.0f}" if ages else "–"
        print(f"| {p} | {v} | {len(rs)} | {fmt_ci(f('throughput'))} | {fmt_ci(f('throughput_window'))} | "
              f"{sum(so) / len(so):.1f} ({max(so):.0f}) | {age} | {sum(f('missions_by_vehicle.min')) / len(rs):.1f} | "
              f"{sum(f('plan_time_mean_us')) / len(rs):.0f} | {viol} | {contacts} |")
