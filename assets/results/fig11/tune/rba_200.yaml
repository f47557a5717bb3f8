# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner rba --params replan_after,delta,horizon --out assets/results/fig11/tune/rba_200.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 200 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 200 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.324073 cells/s -> tuned 0.332683 cells/s (83 points, 249 runs, 1480.01 s wall)
# 2 starts (--start-seed 1):
#   from delta 36, horizon 3, replan_after 0.1 (0.324073) -> delta 13.5, horizon 1.5, replan_after 0.1 (0.332683, 2 passes)
#   from delta 71.1628, horizon 11.073, replan_after 0.120267 (0.295888) -> delta 71.1628, horizon 1.38413, replan_after 0.1 (0.332683, 2 passes)
planner:
  rba:
    delta: 13.5
    horizon: 1.5
    replan_after: 0.1
