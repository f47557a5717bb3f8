# Paper Fig. 12 done the paper's way (issue 13): AHA with its Fig. 11 tuning on the 20x20 torus; every vehicle is
# inactive once in every five missions, at a uniformly random moment of that five-mission cycle, for one mean mission
# time (measured without faults at the same density: assets/results/fig12/by_density.yaml); 1000 s runs averaged
# over [200 s, 1000 s]. The whole protocol: scenarios/paper/fig12_paper.sh.
grid: {size: 20, wrap: true}
dynamics: ideal       # the exact profile, as for C6 and C8 (planner experiments)
vehicles: {count: 100}
planner:
  name: aha
  congestion: {enabled: false}
  aha: {delta_0: 0, delta_h: 10, delta_s: 10, delta_block: 10, replan_after: 0.1, congestion: {c_max: 2, tau: 5}}
faults:
  visibility: silent
  inactive_every: {missions: 5, duration: 23, at: random}
seed: 1
duration: 1000
warmup: 200
