# Fig. 12 step 3: AHA + congestion avoidance with (tau, c_max) tuned per density under silent faults (step 2),
# under silent and visible failures; seeds 11..15; 1000 s averaged over [200 s, 1000 s].
base: fig12_paper_base.yaml
set: {planner: {congestion: {enabled: true}}}
by: {vehicles: ../../assets/results/fig12/by_density.yaml}
sweep:
  faults.visibility: [silent, visible]
  vehicles: [40, 80, 120, 160, 200]
  seed: [11, 12, 13, 14, 15]
plot:
  x: vehicles
  y: [avg_speed]
