#!/usr/bin/env python3
"""Fig. 11 analysis (scenarios/paper/fig11_paper.sh): merge the per-density tunings, and the final table.

  fig11_analysis.py merge TUNE_DIR OUT.yaml   tune/<planner>_<vehicles>.yaml -> {vehicles: {planner: {P: {...}}}}
  fig11_analysis.py table RESULTS.csv         Markdown: mean, 95 % CI and n per planner and fleet size, and AHA's
                                              paired lead over the best other planner at each size

Conventions (statistics.md): mean with n and a 95 % t-interval; paired per-seed differences on common seeds; a
lead is significant only when its paired interval excludes 0.
"""
import csv
import glob
import math
import os
import re
import statistics
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ci95 import ci  # noqa: E402  (mean, 95 % t half-width, n: one copy of the t-table)


def parse_fragment(path):
    """The tuned `planner: {P: {...}}` block of a `highways tune` fragment, as {key: value} (flat, dotted), and
    its header's 'defaults X -> tuned Y' scores."""
    values, stack, scores = {}, [], None
    for line in open(path):
        if line.startswith("#"):
            m = re.search(r"defaults ([0-9.eE+-]+) cells/s -> tuned ([0-9.eE+-]+) cells/s", line)
            if m:
                scores = (float(m.group(1)), float(m.group(2)))
            continue
        if not line.strip():
            continue
        indent = len(line) - len(line.lstrip(" "))
        key, _, val = line.strip().partition(":")
        while stack and stack[-1][0] >= indent:
            stack.pop()
        val = val.strip()
        if val == "":
            stack.append((indent, key))
            continue
        path_keys = [k for _, k in stack] + [key]
        if path_keys[:1] != ["planner"] or len(path_keys) < 3:
            raise SystemExit(f"{path}: unexpected key {'.'.join(path_keys)}")
        values[(path_keys[1], ".".join(path_keys[2:]))] = val
    return values, scores


def nest(flat):
    """{'a.b': v} -> YAML flow text {a: {b: v}}."""
    tree = {}
    for k, v in flat.items():
        node = tree
        parts = k.split(".")
        for p in parts[:-1]:
            node = node.setdefault(p, {})
        node[parts[-1]] = v

    def text(n):
        if not isinstance(n, dict):
            return str(n)
        return "{" + ", ".join(f"{k}: {text(v)}" for k, v in n.items()) + "}"
    return text(tree)


def merge(tune_dir, out):
    by = defaultdict(dict)
    notes = defaultdict(list)
    for f in sorted(glob.glob(os.path.join(tune_dir, "*_*.yaml"))):
        m = re.fullmatch(r"(\w+?)_(\d+)\.yaml", os.path.basename(f))
        if not m:
            continue
        planner, n = m.group(1), int(m.group(2))
        values, scores = parse_fragment(f)
        for (p, k), v in values.items():
            by[n].setdefault(p, {})[k] = v
        if scores:
            notes[n].append(f"{planner} {scores[0]:.4f} -> {scores[1]:.4f}")
    if not by:
        raise SystemExit(f"fig11_analysis.py: no tune/<planner>_<vehicles>.yaml files in {tune_dir}")
    with open(out, "w") as f:
        f.write("# Per fleet size: every planner's values tuned at that size (scenarios/paper/fig11_paper.sh,\n"
                "# tuning seeds 1..3; scores are mean avg_speed on those seeds, defaults -> tuned, cells/s).\n")
        for n in sorted(by):
            planners = ", ".join(f"{p}: {nest(kv)}" for p, kv in sorted(by[n].items()))
            f.write(f"{n}: {{planner: {{{planners}}}}}  # {'; '.join(notes[n])}\n")


def table(results):
    with open(results, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("avg_speed", "") != ""]
    speed = defaultdict(dict)  # (vehicles, planner) -> {seed: avg_speed}
    for r in rows:
        n = int(r.get("sweep.vehicles") or r["vehicles"])
        p = r.get("sweep.planner") or r["planner"]
        speed[(n, p)][int(r.get("sweep.seed") or r["seed"])] = float(r["avg_speed"])
    sizes = sorted({n for n, _ in speed})
    planners = sorted({p for _, p in speed}, key=lambda p: ["astar", "myopic", "rba", "fha", "whca", "aha"].index(p)
                      if p in ["astar", "myopic", "rba", "fha", "whca", "aha"] else 99)
    out = ["| vehicles | " + " | ".join(f"{p} avg_speed (cells/s)" for p in planners) + " |",
           "|---|" + "---|" * len(planners)]
    for n in sizes:
        cells = []
        for p in planners:
            xs = list(speed.get((n, p), {}).values())
            if not xs:
                cells.append("–")
                continue
            m, h, k = ci(xs)
            cells.append(f"{m:.4f} ± {h:.4f} (n = {k})")
        out.append(f"| {n} | " + " | ".join(cells) + " |")
    out += ["", "AHA's lead over the best other planner at each size (paired by seed; significant when the 95 % "
            "interval excludes 0):", "",
            "| vehicles | next best | AHA − next (cells/s) | 95 % CI | n | significant |", "|---|---|---|---|---|---|"]
    for n in sizes:
        if (n, "aha") not in speed:
            continue
        others = [(statistics.fmean(speed[(n, p)].values()), p) for p in planners if p != "aha" and (n, p) in speed]
        if not others:
            continue
        _, nxt = max(others)
        common = sorted(set(speed[(n, "aha")]) & set(speed[(n, nxt)]))
        d = [speed[(n, "aha")][s] - speed[(n, nxt)][s] for s in common]
        m, h, k = ci(d)
        sig = "yes" if not math.isnan(h) and (m - h > 0 or m + h < 0) else "no"
        out.append(f"| {n} | {nxt} | {m:+.4f} | [{m - h:+.4f}, {m + h:+.4f}] | {k} | {sig} |")
    print("\n".join(out))


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "merge":
        merge(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 3 and sys.argv[1] == "table":
        table(sys.argv[2])
    else:
        raise SystemExit(__doc__)
