# AHA's time-augmented horizon (planner.aha.horizon, default 20 s) against 15 s and 10 s on the Fig. 11 set-up
# (20x20 torus, 20..200 vehicles, the Table 1 values of fig11_base.yaml), tuning seeds 1-3, 200 s per run (90 runs):
# what a shorter horizon would cost in average speed (docs/performance.md, "A shorter AHA horizon").
#   highways sweep scenarios/paper/aha_horizon_sweep.yaml --out out/aha_horizon --jobs 1
#   python3 scenarios/paper/aha_horizon_table.py out/aha_horizon/results.csv
base: fig11_base.yaml
sweep:
  planner: [aha]
  planner.aha.horizon: [10, 15, 20]
  vehicles: {from: 20, to: 200, step: 20}
  seed: [1, 2, 3]
plot:
  x: vehicles
  y: [avg_speed, throughput]
