# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner myopic --params replan_after,delta --out assets/results/fig11/tune/myopic_120.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 120 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 120 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.408606 cells/s -> tuned 0.41281 cells/s (54 points, 162 runs, 269.058 s wall)
# 2 starts (--start-seed 1):
#   from delta 21, replan_after 0.1 (0.408606) -> delta 26.25, replan_after 0.1 (0.41281, 2 passes)
#   from delta 41.5117, replan_after 0.120267 (0.408791) -> delta 62.2676, replan_after 0.1 (0.410673, 2 passes)
planner:
  myopic:
    delta: 26.25
    replan_after: 0.1
