# Base scenario of the paper's Fig. 11 and Table 1: 20x20 torus, density 0.25 (100 vehicles), 200 s simulated.
# The per-planner blocks hold the parameters tuned with `highways tune` (see README "Results"); congestion
# avoidance is switched per run with planner.congestion.enabled (fig11_sweep.yaml sweeps it).
grid: {size: 20, wrap: true}
vehicles: {count: 100}
planner:
  name: aha
  congestion: {enabled: false}
  # Tuned by scenarios/paper/table1_tune.sh (assets/results/tune_*.yaml), density 0.25 on 20x20 after 200 s:
  myopic: {delta: 21, replan_after: 0.1, congestion: {c_max: 1.25, tau: 3.75}}
  rba: {delta: 36, horizon: 3, replan_after: 0.1, congestion: {c_max: 2, tau: 6.25}}
  fha: {delta: 6, horizon: 2.25, replan_after: 0.1, congestion: {c_max: 0.5, tau: 10}}
  aha: {delta_0: 0, delta_h: 10, delta_s: 10, delta_block: 10, replan_after: 0.1, congestion: {c_max: 0, tau: 0.001}}
seed: 1
duration: 200
