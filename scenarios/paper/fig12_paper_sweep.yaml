# Fig. 12 step 3, the final table: AHA without congestion avoidance under silent and visible failures (one mean
# mission time each, per density); seeds 11..15; 1000 s averaged over [200 s, 1000 s]. CA runs:
# fig12_paper_ca_sweep.yaml; the no-fault reference: fig12_paper_nofault_sweep.yaml.
base: fig12_paper_base.yaml
by: {vehicles: ../../assets/results/fig12/mission_time.yaml}
sweep:
  faults.visibility: [silent, visible]
  vehicles: [40, 80, 120, 160, 200]
  seed: [11, 12, 13, 14, 15]
plot:
  x: vehicles
  y: [avg_speed]
