# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner myopic --params congestion.tau,congestion.c_max --out assets/results/tune_myopic_ca.yaml --seeds 3 --passes 1 --refinements 2 --set planner.congestion.enabled=true --include assets/results/tune_myopic.yaml
# 20x20, 100 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.429254 cells/s -> tuned 0.431324 cells/s (13 points, 39 runs, 93.1838 s wall)
planner:
  myopic:
    congestion:
      c_max: 1.25
      tau: 3.75
