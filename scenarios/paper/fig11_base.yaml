# Base scenario of the paper's Fig. 11 and Table 1: 20x20 torus, density 0.25 (100 vehicles), 200 s simulated.
# The per-planner blocks hold the parameters tuned with `highways tune` (see README "Results"); congestion
# avoidance is switched per run with planner.congestion.enabled (fig11_sweep.yaml sweeps it).
grid: {size: 20, wrap: true}
vehicles: {count: 100}
planner:
  name: aha
  congestion: {enabled: false}
seed: 1
duration: 200
