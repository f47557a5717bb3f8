# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner myopic --params replan_after,delta --out assets/results/fig11/tune/myopic_80.yaml --seeds 3 --passes 10 --starts 3 --jobs 1 --dynamics ideal --vehicles 80 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 80 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.461863 cells/s -> tuned 0.474391 cells/s (90 points, 270 runs, 146.645 s wall)
# 3 starts (--start-seed 1):
#   from delta 21, replan_after 0.1 (0.461863) -> delta 23.625, replan_after 0.15 (0.471641, 2 passes)
#   from delta 41.5117, replan_after 0.120267 (0.467726) -> delta 41.5117, replan_after 0.120267 (0.467726, 1 passes)
#   from delta 17.9979, replan_after 0.3691 (0.457632) -> delta 19.1228, replan_after 0.129762 (0.474391, 3 passes)
planner:
  myopic:
    delta: 19.1228
    replan_after: 0.129762
