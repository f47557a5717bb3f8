# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner aha --params replan_after,delta_h,delta_s,delta_block,delta_0 --out assets/results/fig11/tune/aha_120.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 120 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 120 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.49945 cells/s -> tuned 0.507416 cells/s (182 points, 546 runs, 388.526 s wall)
# 2 starts (--start-seed 1):
#   from delta_0 0, delta_block 10, delta_h 10, delta_s 10, replan_after 0.1 (0.49945) -> delta_0 0.25, delta_block 10.9375, delta_h 13.75, delta_s 10, replan_after 0.125 (0.507416, 3 passes)
#   from delta_0 0.888529, delta_block 8.57041, delta_h 19.7675, delta_s 36.91, replan_after 0.120267 (0.48122) -> delta_0 0.888529, delta_block 6.96346, delta_h 29.6513, delta_s 6.92062, replan_after 0.11275 (0.503844, 2 passes)
planner:
  aha:
    delta_0: 0.25
    delta_block: 10.9375
    delta_h: 13.75
    delta_s: 10
    replan_after: 0.125
