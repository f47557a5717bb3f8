# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner aha --params replan_after,delta_h,delta_s,delta_block,delta_0 --out assets/results/fig11/tune/aha_160.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 160 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 160 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.411591 cells/s -> tuned 0.41463 cells/s (142 points, 426 runs, 1586.5 s wall)
# 2 starts (--start-seed 1):
#   from delta_0 0, delta_block 10, delta_h 10, delta_s 10, replan_after 0.1 (0.411591) -> delta_0 0, delta_block 10, delta_h 13.75, delta_s 11.25, replan_after 0.1 (0.41463, 2 passes)
#   from delta_0 0.888529, delta_block 8.57041, delta_h 19.7675, delta_s 36.91, replan_after 0.120267 (0.393971) -> delta_0 0.888529, delta_block 9.6417, delta_h 27.7981, delta_s 9.2275, replan_after 0.1 (0.414446, 3 passes)
planner:
  aha:
    delta_0: 0
    delta_block: 10
    delta_h: 13.75
    delta_s: 11.25
    replan_after: 0.1
