# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner myopic --params replan_after,delta --out assets/results/fig11/tune/myopic_160.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 160 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 160 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.358673 cells/s -> tuned 0.364685 cells/s (72 points, 216 runs, 569.381 s wall)
# 2 starts (--start-seed 1):
#   from delta 21, replan_after 0.1 (0.358673) -> delta 88.5938, replan_after 0.1 (0.364685, 3 passes)
#   from delta 41.5117, replan_after 0.120267 (0.358735) -> delta 67.4566, replan_after 0.1 (0.364124, 2 passes)
planner:
  myopic:
    delta: 88.5938
    replan_after: 0.1
