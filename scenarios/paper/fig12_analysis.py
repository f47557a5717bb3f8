#!/usr/bin/env python3
"""Fig. 12 analysis (scenarios/paper/fig12_paper.sh): mission times, the CA tuning pick, the final table.

Conventions (statistics.md): mean with n and a 95 % t-interval; paired per-seed differences for comparisons on
common seeds; a lead is significant only when its paired interval excludes 0.
"""
import csv
import os
import statistics
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ci95 import ci  # noqa: E402  (mean, 95 % t half-width, n)


def rows(path):
    """The runs of a results.csv that have results (a run cut short by the time budget has none)."""
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(f) if r.get("avg_speed", "") != ""]


def col(r, *names):
    for k in names:
        if k in r and r[k] != "":
            return r[k]
    raise KeyError(f"none of {names} in {sorted(r)}")


def mission_time(results, out):
    by = defaultdict(list)
    for r in rows(results):
        n = int(col(r, "vehicles"))
        window = float(col(r, "sim_time_s")) - float(col(r, "warmup_s"))
        by[n].append(n * window / float(col(r, "missions_completed")))
    with open(out, "w") as f:
        f.write("# Mean mission time of AHA without faults (fig12_mission_time_sweep.yaml: 1000 s, averaged over\n"
                "# [200 s, 1000 s], seeds 101..103): vehicles x window / missions; mean, 95 % CI, n.\n")
        for n in sorted(by):
            m, h, k = ci(by[n])
            f.write(f"{n}: {{faults: {{inactive_every: {{duration: {m:.2f}}}}}}}  # {m:.2f} +- {h:.2f} s, n = {k}\n")


def load_mission_times(path):
    out = {}
    for line in open(path):
        line = line.split("#")[0].strip()
        if not line:
            continue
        n, rest = line.split(":", 1)
        out[int(n)] = float(rest.split("duration:")[1].split("}")[0])
    return out


def tune(results, mt_path, out):
    mt = load_mission_times(mt_path)
    cells = defaultdict(list)
    for r in rows(results):
        key = (int(col(r, "vehicles")), float(col(r, "sweep.planner.aha.congestion.tau")),
               float(col(r, "sweep.planner.aha.congestion.c_max")))
        cells[key].append(float(col(r, "avg_speed")))
    best = {}
    print("# CA tuning under silent faults (fig12_ca_tune_sweep.yaml), tuning seeds 1..3, 600 s over [200, 600] s\n")
    print("avg_speed, cells/s, mean ± 95 % CI (n = 3); the pick is the highest mean per density.\n")
    for n in sorted({k[0] for k in cells}):
        print(f"## {n} vehicles (mission time {mt[n]:.2f} s)\n")
        taus = sorted({k[1] for k in cells if k[0] == n})
        cms = sorted({k[2] for k in cells if k[0] == n})
        print("| tau \\ c_max | " + " | ".join(f"{c:g}" for c in cms) + " |")
        print("|---|" + "---|" * len(cms))
        for t in taus:
            cellstr = []
            for c in cms:
                m, h, k = ci(cells[(n, t, c)])
                cellstr.append(f"{m:.4f} ± {h:.4f}")
            print(f"| {t:g} | " + " | ".join(cellstr) + " |")
        pick = max(((t, c) for t in taus for c in cms), key=lambda tc: statistics.fmean(cells[(n, tc[0], tc[1])]))
        best[n] = pick
        print(f"\npick: tau = {pick[0]:g} s, c_max = {pick[1]:g} s\n")
    with open(out, "w") as f:
        f.write("# Per density: one mean mission time (fig12_mission_time_sweep.yaml) and the CA (tau, c_max) tuned\n"
                "# under silent faults (fig12_ca_tune_sweep.yaml, assets/results/fig12/ca_tune.md).\n")
        for n in sorted(best):
            t, c = best[n]
            f.write(f"{n}: {{faults: {{inactive_every: {{duration: {mt[n]:.2f}}}}}, "
                    f"planner: {{aha: {{congestion: {{tau: {t:g}, c_max: {c:g}}}}}}}}}\n")


def table(nofault_csv, faults_csv, faults_ca_csv, by_density):
    speed = {}
    for r in rows(nofault_csv):
        speed[("none", False, int(col(r, "vehicles")), int(col(r, "seed")))] = float(col(r, "avg_speed"))
    for path, ca in [(faults_csv, False), (faults_ca_csv, True)]:
        for r in rows(path):
            vis = col(r, "sweep.faults.visibility")
            speed[(vis, ca, int(col(r, "vehicles")), int(col(r, "seed")))] = float(col(r, "avg_speed"))
    densities = sorted({k[2] for k in speed})
    seeds = sorted({k[3] for k in speed})
    print("# Fig. 12 the paper's way: AHA, 20x20 torus, 1000 s averaged over [200 s, 1000 s], seeds "
          f"{seeds[0]}..{seeds[-1]} (n = {len(seeds)})\n")
    print("Every vehicle is inactive once per five-mission cycle, at a uniformly random moment, for one mean mission "
          "time (no faults, same density). CA: congestion avoidance with (tau, c_max) tuned per density under "
          "silent faults on seeds 1..3 (ca_tune.md). avg_speed of working vehicles, cells/s, mean ± 95 % CI.\n")
    print("Per-density settings (by_density.yaml):\n\n```")
    print(open(by_density).read().strip())
    print("```\n")
    print("| vehicles | no faults | silent | silent + CA | visible | visible + CA |")
    print("|---|---|---|---|---|---|")
    for n in densities:
        cellstr = []
        for key in [("none", False), ("silent", False), ("silent", True), ("visible", False), ("visible", True)]:
            xs = [speed[(key[0], key[1], n, s)] for s in seeds if (key[0], key[1], n, s) in speed]
            if not xs:
                cellstr.append("—")
                continue
            m, h, k = ci(xs)
            cellstr.append(f"{m:.4f} ± {h:.4f}")
        print(f"| {n} | " + " | ".join(cellstr) + " |")
    print(f"\nPaired per-seed differences (cells/s, mean ± 95 % CI, n = {len(seeds)}). loss = no faults − faults (both"
          " without CA); gain = (faults + CA) − faults; recovered = gain / loss.\n")
    print("| vehicles | visibility | loss | gain from CA | recovered | CA recovers most of the loss? |")
    print("|---|---|---|---|---|---|")
    for n in densities:
        for vis in ["silent", "visible"]:
            if not all((vis, True, n, s) in speed for s in seeds):
                continue
            loss = [speed[("none", False, n, s)] - speed[(vis, False, n, s)] for s in seeds]
            gain = [speed[(vis, True, n, s)] - speed[(vis, False, n, s)] for s in seeds]
            lm, lh, _ = ci(loss)
            gm, gh, _ = ci(gain)
            rec = gm / lm if lm != 0 else float("nan")
            if lm - lh <= 0:
                verdict = "no significant loss"
            elif gm - gh > 0.5 * lm:
                verdict = "yes (gain > half the loss, significant)"
            elif gm + gh < 0:
                verdict = "no: CA is significantly slower"
            elif gm - gh > 0:
                verdict = "partly (significant gain, under half the loss)"
            else:
                verdict = "inconclusive (gain interval includes 0)"
            print(f"| {n} | {vis} | {lm:+.4f} ± {lh:.4f} | {gm:+.4f} ± {gh:.4f} | {rec:.2f} | {verdict} |")


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "mission-time":
        mission_time(sys.argv[2], sys.argv[3])
    elif cmd == "tune":
        tune(sys.argv[2], sys.argv[3], sys.argv[4])
    elif cmd == "table":
        table(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5])
    else:
        sys.exit(f"unknown step {cmd}")
