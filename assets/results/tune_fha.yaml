# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner fha --params replan_after,delta,horizon --out assets/results/tune_fha.yaml --seeds 3 --passes 1 --refinements 2 --set planner.congestion.enabled=false
# 20x20, 100 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.381152 cells/s -> tuned 0.501875 cells/s (20 points, 60 runs, 220.694 s wall)
planner:
  fha:
    delta: 6
    horizon: 2.25
    replan_after: 0.1
