# Fig. 12 step 2: (tau, c_max) of congestion avoidance tuned jointly on a grid, under silent faults, at each
# density; tuning seeds 1..3 (never the final seeds 11..15), 600 s runs averaged over [200 s, 600 s].
base: fig12_paper_base.yaml
set: {duration: 600, planner: {congestion: {enabled: true}}}
by: {vehicles: ../../assets/results/fig12/mission_time.yaml}
sweep:
  vehicles: [40, 80, 120, 160, 200]
  planner.aha.congestion.tau: [2, 5, 10, 20]
  planner.aha.congestion.c_max: [0.5, 1, 2, 4]
  seed: [1, 2, 3]
plot:
  x: vehicles
  y: [avg_speed]
