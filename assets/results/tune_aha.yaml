# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner aha --params replan_after,delta_h,delta_s,delta_0 --out assets/results/tune_aha.yaml --seeds 3 --passes 1 --refinements 2 --set planner.congestion.enabled=false
# 20x20, 100 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.483342 cells/s -> tuned 0.560926 cells/s (26 points, 78 runs, 381.569 s wall)
planner:
  aha:
    delta_0: 0
    delta_h: 10
    delta_s: 10
    replan_after: 0.1
