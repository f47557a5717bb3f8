# C6 settled: is delta_h > delta_s at AHA's optimum once delta_s means a perpendicular crossing only?
# 2-D grid over (delta_h, delta_s) at density 0.25 (20x20 torus, 100 vehicles, 200 s), delta_block = 10 and
# delta_0 = 0 held at their Fig. 11 values, at t-hat (replan_after) 0.1 s and 2 s; 10 seeds (11..20, disjoint
# from the tuning seeds 1..3): 4 x 4 x 2 x 10 = 320 runs.
#   highways sweep scenarios/paper/c6_sweep.yaml --out assets/results/c6 --jobs 2
# Paired tables: highways compare assets/results/c6 --a 'replan_after=0.1 delta_s=10 delta_h=10' --b ...
base: fig11_base.yaml
set: {planner: {name: aha, congestion: {enabled: false}}}
sweep:
  planner.aha.replan_after: [0.1, 2]
  planner.aha.delta_s: [2, 5, 10, 20]
  planner.aha.delta_h: [2, 5, 10, 20]
  seed: {from: 11, to: 20}
plot:
  x: sweep.planner.aha.delta_h
  y: [avg_speed]
  series: [sweep.planner.aha.replan_after, sweep.planner.aha.delta_s]
