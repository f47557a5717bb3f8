# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner fha --params replan_after,delta,horizon --out assets/results/fig11/tune/fha_80.yaml --seeds 3 --passes 10 --starts 3 --jobs 1 --dynamics ideal --vehicles 80 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 80 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.544358 cells/s -> tuned 0.545251 cells/s (113 points, 339 runs, 102.108 s wall)
# 3 starts (--start-seed 1):
#   from delta 6, horizon 2.25, replan_after 0.1 (0.544358) -> delta 6, horizon 2.25, replan_after 0.1 (0.544358, 1 passes)
#   from delta 11.8605, horizon 8.30475, replan_after 0.120267 (0.504822) -> delta 11.8605, horizon 1.0381, replan_after 0.1 (0.543666, 2 passes)
#   from delta 5.1409, horizon 4.66379, replan_after 0.1 (0.533701) -> delta 5.1409, horizon 2.33189, replan_after 0.10625 (0.545251, 3 passes)
planner:
  fha:
    delta: 5.1409
    horizon: 2.33189
    replan_after: 0.10625
