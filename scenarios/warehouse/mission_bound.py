#!/usr/bin/env python3
"""Free-flow bound and mission-time decomposition from `highways run --missions FILE.csv` logs.

    mission_bound.py [--map MAP] [--vehicles N] [--fixed C] [--duration S] [--skip-first] RUN.csv [RUN.csv ...]

For each log (one run) it prints: missions, mean mission time T (end - start), and its parts: free flow F (fewest
moves + turns with nobody else on the floor, the log's free_flow_steps: seconds in unit time), detour (time moving
and turning beyond F: extra cells and turns) and standing (idle + planned waits + blocked inside a leg); then the
throughput a fleet of N would reach if nobody ever waited or detoured, bound = N / (F + C), with C the fixed time
per mission the model adds (default 0: a lone vehicle with plain A* needs exactly F, see MissionLog's test), and
N / T (Little's law; throughput is a little lower because of the missions still under way at the end).
With --map (an RHCR Kiva or MovingAI map file), F is recomputed here by its own breadth-first search over (cell,
orientation) and checked against the log (a mismatch is an error, exit 1), and F_rhcr is added: the free flow of
the same missions under RHCR's motion model (four headings, forward moves only, 1 step per move and per 90° turn;
the start heading is the better of the two along our vehicle's axis).
Missions that start at t = 0 (from the random start cells, not from an endpoint) are left out with --skip-first.
With several logs it also prints mean +- 95 % t-interval over the runs (n = number of logs).
"""
import argparse
import csv
import math
import statistics
import sys
from collections import deque

T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228}


def read_map(path):
    """Blocked cells of a map file as a set of (i, j); returns (width, height, blocked)."""
    with open(path) as f:
        lines = [l.rstrip("\n") for l in f]
    if lines[0].startswith("type"):
        h = int(lines[1].split()[1])
        w = int(lines[2].split()[1])
        body = lines[4:4 + h]
        free = set(".GS")
    else:
        h, w = (int(x) for x in lines[0].split(","))
        body = lines[4:4 + h]
        free = set(".er")
    blocked = {(i, j) for j, row in enumerate(body) for i, ch in enumerate(row[:w]) if ch not in free}
    return w, h, blocked


def free_flow(w, h, blocked, start, r, target):
    """Fewest moves (one cell along the axis of r, either way) plus turns (toggle H/V) from (start, r) to target."""
    if start == target:
        return 0
    dist = {(start, r): 0}
    q = deque([(start, r)])
    while q:
        c, o = q.popleft()
        d = dist[(c, o)]
        steps = [(1, 0), (-1, 0)] if o == "H" else [(0, 1), (0, -1)]
        for di, dj in steps:
            n = (c[0] + di, c[1] + dj)
            if not (0 <= n[0] < w and 0 <= n[1] < h) or n in blocked:
                continue
            if n == target:
                return d + 1
            if (n, o) not in dist:
                dist[(n, o)] = d + 1
                q.append((n, o))
        t = (c, "V" if o == "H" else "H")
        if t not in dist:
            dist[t] = d + 1
            q.append(t)
    return -1


def free_flow_rhcr(w, h, blocked, start, r, target):
    """Fewest forward moves plus 90° turns from start (heading along axis r, the better way) to target."""
    heads = [(1, 0), (-1, 0)] if r == "H" else [(0, 1), (0, -1)]
    dist = {(start, d): 0 for d in heads}
    q = deque(dist)
    while q:
        c, (di, dj) = q.popleft()
        d = dist[(c, (di, dj))]
        if c == target:
            return d
        n = (c[0] + di, c[1] + dj)
        nxt = [((c, (dj, -di)), d + 1), ((c, (-dj, di)), d + 1)]
        if 0 <= n[0] < w and 0 <= n[1] < h and n not in blocked:
            nxt.append(((n, (di, dj)), d + 1))
        for k, dk in nxt:
            if k not in dist:
                dist[k] = dk
                q.append(k)
    return -1


def ci(xs):
    """(mean, half-width of the 95 % t-interval) of xs."""
    m = statistics.fmean(xs)
    if len(xs) < 2:
        return m, float("nan")
    return m, T975[len(xs) - 1] * statistics.stdev(xs) / math.sqrt(len(xs))


def analyse(path, args, grid):
    rows = list(csv.DictReader(open(path)))
    if args.skip_first:
        rows = [r for r in rows if float(r["start_s"]) > 0]
    if not rows:
        sys.exit(f"{path}: no missions")
    f = lambda k: [float(r[k]) for r in rows]
    F_rhcr = []
    if grid:
        for r in rows:
            F_rhcr.append(free_flow_rhcr(*grid, (int(r["from_i"]), int(r["from_j"])), r["from_r"],
                                         (int(r["target_i"]), int(r["target_j"]))))
            mine = free_flow(*grid, (int(r["from_i"]), int(r["from_j"])), r["from_r"],
                             (int(r["target_i"]), int(r["target_j"])))
            if mine != int(r["free_flow_steps"]):
                print(f"{path}: free flow mismatch for {r}: log {r['free_flow_steps']}, here {mine}")
                sys.exit(1)
    T = [e - s for s, e in zip(f("start_s"), f("end_s"))]
    F = f("free_flow_steps")
    mov, turn = f("moving_s"), f("turning_s")
    idle, wait, blk = f("idle_s"), f("waiting_s"), f("blocked_s")
    n = args.vehicles
    res = {
        "missions": len(rows),
        "T": statistics.fmean(T),
        "F": statistics.fmean(F),
        "cells": statistics.fmean(f("cells")),
        "moving": statistics.fmean(mov),
        "turning": statistics.fmean(turn),
        "detour": statistics.fmean([m + t - ff for m, t, ff in zip(mov, turn, F)]),
        "idle": statistics.fmean(idle),
        "waiting": statistics.fmean(wait),
        "blocked": statistics.fmean(blk),
    }
    res["bound"] = n / (res["F"] + args.fixed)
    res["little"] = n / res["T"]
    if grid:
        res["F_rhcr"] = statistics.fmean(F_rhcr)
        res["bound_rhcr"] = n / res["F_rhcr"]
    if args.duration:
        res["throughput"] = len([r for r in csv.DictReader(open(path))]) / args.duration
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("logs", nargs="+")
    ap.add_argument("--map", help="map file: recompute and check free_flow_steps")
    ap.add_argument("--vehicles", type=int, default=100, help="fleet size N of the bound (default 100)")
    ap.add_argument("--fixed", type=float, default=0.0, help="fixed time per mission C of the bound, s (default 0)")
    ap.add_argument("--duration", type=float, default=0, help="run duration, s: also print missions / duration")
    ap.add_argument("--skip-first", action="store_true", help="leave out the missions that start at t = 0")
    args = ap.parse_args()
    grid = read_map(args.map) if args.map else None
    keys = ["missions", "T", "F", "cells", "moving", "turning", "detour", "idle", "waiting", "blocked", "bound",
            "little"] + (["F_rhcr", "bound_rhcr"] if grid else []) + (["throughput"] if args.duration else [])
    print("| log | " + " | ".join(keys) + " |")
    print("|---" * (len(keys) + 1) + "|")
    all_res = []
    for p in args.logs:
        r = analyse(p, args, grid)
        all_res.append(r)
        print(f"| {p} | " + " | ".join(f"{r[k]:.3f}" if isinstance(r[k], float) else str(r[k]) for k in keys) + " |")
    if len(all_res) > 1:
        cells = []
        for k in keys:
            m, h = ci([r[k] for r in all_res])
            cells.append(f"{m:.3f} ± {h:.3f}")
        print(f"| mean ± 95 % CI (n = {len(all_res)}) | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

