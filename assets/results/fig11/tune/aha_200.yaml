# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner aha --params replan_after,delta_h,delta_s,delta_block,delta_0 --out assets/results/fig11/tune/aha_200.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 200 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 200 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.320651 cells/s -> tuned 0.32809 cells/s (169 points, 507 runs, 1193.31 s wall)
# 2 starts (--start-seed 1):
#   from delta_0 0, delta_block 10, delta_h 10, delta_s 10, replan_after 0.1 (0.320651) -> delta_0 0, delta_block 10, delta_h 20, delta_s 12.5, replan_after 0.1 (0.32809, 3 passes)
#   from delta_0 0.888529, delta_block 8.57041, delta_h 19.7675, delta_s 36.91, replan_after 0.120267 (0.310841) -> delta_0 0.888529, delta_block 8.5704, delta_h 19.7675, delta_s 9.2275, replan_after 0.16208 (0.324828, 3 passes)
planner:
  aha:
    delta_0: 0
    delta_block: 10
    delta_h: 20
    delta_s: 12.5
    replan_after: 0.1
