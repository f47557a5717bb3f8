# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner fha --params congestion.tau,congestion.c_max --out assets/results/tune_fha_ca.yaml --seeds 3 --passes 1 --refinements 2 --set planner.congestion.enabled=true --include assets/results/tune_fha.yaml
# 20x20, 100 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.495679 cells/s -> tuned 0.503137 cells/s (15 points, 45 runs, 146.308 s wall)
planner:
  fha:
    congestion:
      c_max: 0.5
      tau: 10
