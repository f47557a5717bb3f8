# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner myopic --params replan_after,delta --out assets/results/fig11/tune/myopic_40.yaml --seeds 3 --passes 10 --starts 3 --jobs 1 --dynamics ideal --vehicles 40 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 40 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.577197 cells/s -> tuned 0.577197 cells/s (85 points, 255 runs, 61.273 s wall)
# 3 starts (--start-seed 1):
#   from delta 21, replan_after 0.1 (0.577197) -> delta 21, replan_after 0.1 (0.577197, 1 passes)
#   from delta 41.5117, replan_after 0.120267 (0.555439) -> delta 41.5117, replan_after 0.1 (0.577197, 2 passes)
#   from delta 17.9979, replan_after 0.3691 (0.573613) -> delta 11.8112, replan_after 0.3691 (0.574642, 3 passes)
planner:
  myopic:
    delta: 21
    replan_after: 0.1
