# Fig. 12 step 3, the no-fault reference of the final table: AHA without CA, same seeds and densities.
base: fig12_paper_base.yaml
set: {faults: {inactive_every: {missions: 0}}}
sweep:
  vehicles: [40, 80, 120, 160, 200]
  seed: [11, 12, 13, 14, 15]
plot:
  x: vehicles
  y: [avg_speed]
