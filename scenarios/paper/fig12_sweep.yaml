# Paper Fig. 12: robustness of AHA to inactive vehicles, without and with congestion avoidance, over densities
# (40..200 vehicles on 20x20), with the faults off (missions: 0) as the reference; 3 seeds (11-13: AHA's values
# were tuned on 1-3), 200 s (60 runs).
#   highways sweep scenarios/paper/fig12_sweep.yaml --out out/fig12
base: fig12_robustness.yaml
sweep:
  faults.inactive_every.missions: [0, 5]
  planner.congestion.enabled: [false, true]
  vehicles: [40, 80, 120, 160, 200]
  seed: [11, 12, 13]
