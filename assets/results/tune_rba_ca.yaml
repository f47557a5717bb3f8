# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner rba --params congestion.tau,congestion.c_max --out assets/results/tune_rba_ca.yaml --seeds 3 --passes 1 --refinements 2 --set planner.congestion.enabled=true --include assets/results/tune_rba.yaml
# 20x20, 100 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.477573 cells/s -> tuned 0.482862 cells/s (13 points, 39 runs, 303.214 s wall)
planner:
  rba:
    congestion:
      c_max: 2
      tau: 6.25
