# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner rba --params replan_after,delta,horizon --out assets/results/fig11/tune/rba_40.yaml --seeds 3 --passes 10 --starts 3 --jobs 1 --dynamics ideal --vehicles 40 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 40 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.547667 cells/s -> tuned 0.598788 cells/s (179 points, 537 runs, 331.843 s wall)
# 3 starts (--start-seed 1):
#   from delta 36, horizon 3, replan_after 0.1 (0.547667) -> delta 36, horizon 1.5, replan_after 0.25 (0.598788, 2 passes)
#   from delta 71.1628, horizon 11.073, replan_after 0.120267 (0.576671) -> delta 71.1628, horizon 4.15238, replan_after 0.215636 (0.593497, 4 passes)
#   from delta 30.8454, horizon 6.21839, replan_after 0.1 (0.585917) -> delta 30.8454, horizon 5.44109, replan_after 0.1125 (0.595875, 3 passes)
planner:
  rba:
    delta: 36
    horizon: 1.5
    replan_after: 0.25
