# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner aha --params replan_after,delta_h,delta_s,delta_block,delta_0 --out assets/results/fig11/tune/aha_80.yaml --seeds 3 --passes 10 --starts 3 --jobs 1 --dynamics ideal --vehicles 80 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 80 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.599534 cells/s -> tuned 0.608284 cells/s (248 points, 744 runs, 243.345 s wall)
# 3 starts (--start-seed 1):
#   from delta_0 0, delta_block 10, delta_h 10, delta_s 10, replan_after 0.1 (0.599534) -> delta_0 0, delta_block 9.375, delta_h 15, delta_s 9.375, replan_after 0.1 (0.608284, 3 passes)
#   from delta_0 0.888529, delta_block 8.57041, delta_h 19.7675, delta_s 36.91, replan_after 0.120267 (0.582434) -> delta_0 0.888529, delta_block 8.57041, delta_h 22.2384, delta_s 11.5344, replan_after 0.1353 (0.604398, 3 passes)
#   from delta_0 1.58799, delta_block 5.5173, delta_h 28.4691, delta_s 10.6605, replan_after 0.20728 (0.599707) -> delta_0 0.793995, delta_block 6.55179, delta_h 19.5725, delta_s 10.6605, replan_after 0.10364 (0.606338, 2 passes)
planner:
  aha:
    delta_0: 0
    delta_block: 9.375
    delta_h: 15
    delta_s: 9.375
    replan_after: 0.1
