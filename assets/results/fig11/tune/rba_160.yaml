# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner rba --params replan_after,delta,horizon --out assets/results/fig11/tune/rba_160.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 160 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 160 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.388038 cells/s -> tuned 0.394582 cells/s (94 points, 282 runs, 306.002 s wall)
# 2 starts (--start-seed 1):
#   from delta 36, horizon 3, replan_after 0.1 (0.388038) -> delta 15.1875, horizon 2.25, replan_after 0.1 (0.394582, 3 passes)
#   from delta 71.1628, horizon 11.073, replan_after 0.120267 (0.365925) -> delta 71.1628, horizon 2.76825, replan_after 0.1 (0.394291, 2 passes)
planner:
  rba:
    delta: 15.1875
    horizon: 2.25
    replan_after: 0.1
