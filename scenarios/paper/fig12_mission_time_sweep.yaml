# Fig. 12 step 1: the mean mission time of AHA without faults at each density (1000 s, warm-up 200 s), on seeds
# 101..103 (used for nothing else). scenarios/paper/fig12_paper.sh turns it into by_density.yaml.
base: fig12_paper_base.yaml
set: {faults: {inactive_every: {missions: 0}}}
sweep:
  vehicles: [40, 80, 120, 160, 200]
  seed: [101, 102, 103]
