# Paper Fig. 12 base: AHA on the 20x20 torus; every vehicle becomes inactive after every 5th mission for one
# mean mission time (23 s: 100 vehicles x 200 s / 881 missions of AHA at density 0.25 without faults, measured
# here). Inactive vehicles keep their cells, stop talking to the hub and are left out of avg_speed.
#   highways sweep scenarios/paper/fig12_sweep.yaml --out out/fig12
grid: {size: 20, wrap: true}
vehicles: {count: 100}
planner:
  name: aha
  congestion: {enabled: false}
  # AHA as tuned for Fig. 11; congestion avoidance at its defaults (tau 5 s, c_max 2 s): tuning tau/c_max
  # under these faults (assets/results/tune_aha_ca_faults.md) found c_max = 0 best, i.e. CA does not help here.
  aha: {delta_0: 0, delta_h: 10, delta_s: 10, delta_block: 10, replan_after: 0.1, congestion: {c_max: 2, tau: 5}}
faults:
  inactive_every: {missions: 5, duration: 23}
seed: 1
duration: 200
