# Written by scenarios/paper/fig11_paper.sh: every planner with its own tuned values at each density.
base: ../../../scenarios/paper/fig11_base.yaml
by: {vehicles: tuned_by_density.yaml}
set: {planner: {congestion: {enabled: false}}, dynamics: ideal, duration: 200}
sweep:
  planner: [myopic,rba,fha,aha]
  vehicles: [40,80,120,160,200]
  seed: [11, 12, 13, 14, 15, 16, 17, 18, 19, 20]
plot:
  x: vehicles
  y: [avg_speed]
