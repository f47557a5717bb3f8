#!/usr/bin/env python3
"""Markdown table of a finished (or partial) warehouse sweep (kiva_unit_time_sweep / kiva_dynamics_sweep): per
planner and fleet size, n runs, mean ± 95 % CI (t-based, docs/../shared statistics conventions) of throughput and
throughput_window (missions/s), open stalls at the end (mean, max), the mean number of open stalls over the last
half of the run (stalls_open_window: mean ± 95 % CI; runs before it existed show –), those of them standing where they last got closer
(stalls_open_standing: mean, max; runs before it existed show –), the longest wait of a vehicle without getting
closer to its target (no_progress_max_s: mean, max; runs before it existed show –), the longest time of a vehicle
on one mission (mission_time_max_s: mean, max; –  likewise), the fewest missions of any vehicle (mean), mean plan() time (µs) and the I1-I3 violation total.
  python3 scenarios/warehouse/warehouse_table.py assets/results/warehouse/unit_time/results.csv"""
import csv, json, os, sys
from collections import defaultdict

# A run's `stalls` column lists every stall event: at 300+ WHCA* vehicles it outgrows csv's 128 KB field default.
csv.field_size_limit(sys.maxsize)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "paper"))
from ci95 import ci  # noqa: E402  (mean, 95 % t half-width, n)


def fmt_ci(xs, digits=3):
    m, h, _ = ci(xs)
    return f"{m:.{digits}f} ± {h:.{digits}f}" if h == h else f"{m:.{digits}f}"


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
      "| open stalls, mean over the last half | of them standing: mean (max) | oldest open stall at end (s, max) | longest wait without progress (s): mean (max) | longest mission (s): mean (max) | fewest missions of a vehicle (mean) | plan() mean (µs CPU) "
      "| I1-I3 violations | contacts |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for p in order:
    for v in sorted(k[1] for k in cells if k[0] == p):
        rs = cells[(p, v)]
        f = lambda col: [float(r[col]) for r in rs]
        viol = sum(int(float(r[c])) for r in rs for c in
                   ("safety.reservation_overlaps", "safety.footprint_outside", "safety.cannot_stop"))
        contacts = sum(int(float(r.get(c) or 0)) for r in rs for c in ("safety.vehicle_contacts", "safety.obstacle_contacts"))
        so = f("stalls_open")
        ow = [float(r["stalls_open_window"]) for r in rs if r.get("stalls_open_window") not in (None, "")]
        open_window = fmt_ci(ow, 1) if ow else "–"
        st = [float(r["stalls_open_standing"]) for r in rs if r.get("stalls_open_standing") not in (None, "")]
        standing = f"{sum(st) / len(st):.1f} ({max(st):.0f})" if st else "–"
        ages = [a for a in (oldest_open(r) for r in rs) if a is not None]
        age = f"{max(ages):.0f}" if ages else "–"
        waits = [float(r["no_progress_max_s"]) for r in rs if r.get("no_progress_max_s") not in (None, "")]
        wait = f"{sum(waits) / len(waits):.0f} ({max(waits):.0f})" if waits else "–"
        longest = [float(r["mission_time_max_s"]) for r in rs if r.get("mission_time_max_s") not in (None, "")]
        mission = f"{sum(longest) / len(longest):.0f} ({max(longest):.0f})" if longest else "–"
        print(f"| {p} | {v} | {len(rs)} | {fmt_ci(f('throughput'))} | {fmt_ci(f('throughput_window'))} | "
              f"{sum(so) / len(so):.1f} ({max(so):.0f}) | {open_window} | {standing} | {age} | {wait} | {mission} | {sum(f('missions_by_vehicle.min')) / len(rs):.1f} | "
              f"{sum(f('plan_time_mean_us')) / len(rs):.0f} | {viol} | {contacts} |")
