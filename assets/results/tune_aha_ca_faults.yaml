# Tuned by: highways tune scenarios/paper/fig12_robustness.yaml --planner aha --params congestion.tau,congestion.c_max --out assets/results/tune_aha_ca_faults.yaml --seeds 3 --passes 1 --refinements 2 --set planner.congestion.enabled=true --include assets/results/tune_aha.yaml
# 20x20, 100 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.514042 cells/s -> tuned 0.531972 cells/s (11 points, 33 runs, 45.0998 s wall)
planner:
  aha:
    congestion:
      c_max: 0
      tau: 5
