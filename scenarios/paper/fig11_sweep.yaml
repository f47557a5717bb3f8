# Paper Fig. 11: average speed against fleet size on a 20x20 torus, 20..200 vehicles in steps of 20, for
# myopic, RBA, FHA and AHA, each without and with congestion avoidance, 3 seeds, 200 s per run (240 runs).
# Tuned parameters come from the per-planner blocks of the base scenario (Table 1, tuned on seeds 1-3), so the
# sweep runs seeds 11-13.
#   highways sweep scenarios/paper/fig11_sweep.yaml --out out/fig11
base: fig11_base.yaml
sweep:
  planner: [myopic, rba, fha, aha]
  planner.congestion.enabled: [false, true]
  vehicles: {from: 20, to: 200, step: 20}
  seed: [11, 12, 13]
plot:
  x: vehicles
  y: [avg_speed, throughput]
