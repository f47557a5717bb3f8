# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner rba --params replan_after,delta,horizon --out assets/results/fig11/tune/rba_80.yaml --seeds 3 --passes 10 --starts 3 --jobs 1 --dynamics ideal --vehicles 80 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 80 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.506469 cells/s -> tuned 0.514706 cells/s (123 points, 369 runs, 181.622 s wall)
# 3 starts (--start-seed 1):
#   from delta 36, horizon 3, replan_after 0.1 (0.506469) -> delta 10.5469, horizon 3, replan_after 0.1 (0.512534, 3 passes)
#   from delta 71.1628, horizon 11.073, replan_after 0.120267 (0.501525) -> delta 71.1628, horizon 11.073, replan_after 0.180401 (0.504376, 2 passes)
#   from delta 30.8454, horizon 6.21839, replan_after 0.1 (0.51419) -> delta 32.7732, horizon 6.21839, replan_after 0.1 (0.514706, 2 passes)
planner:
  rba:
    delta: 32.7732
    horizon: 6.21839
    replan_after: 0.1
