# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner rba --params replan_after,delta,horizon --out assets/results/fig11/tune/rba_120.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 120 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 120 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.45204 cells/s -> tuned 0.45204 cells/s (67 points, 201 runs, 256.759 s wall)
# 2 starts (--start-seed 1):
#   from delta 36, horizon 3, replan_after 0.1 (0.45204) -> delta 36, horizon 3, replan_after 0.1 (0.45204, 1 passes)
#   from delta 71.1628, horizon 11.073, replan_after 0.120267 (0.430315) -> delta 71.1628, horizon 3.46032, replan_after 0.1 (0.45204, 2 passes)
planner:
  rba:
    delta: 36
    horizon: 3
    replan_after: 0.1
