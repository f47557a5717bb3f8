# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner rba --params replan_after,delta,horizon --out assets/results/tune_rba.yaml --seeds 3 --passes 1 --refinements 2 --set planner.congestion.enabled=false
# 20x20, 100 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.324687 cells/s -> tuned 0.480531 cells/s (23 points, 69 runs, 431.788 s wall)
planner:
  rba:
    delta: 36
    horizon: 3
    replan_after: 0.1
