# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner aha --params replan_after,delta_h,delta_s,delta_block,delta_0 --out assets/results/fig11/tune/aha_40.yaml --seeds 3 --passes 10 --starts 3 --jobs 1 --dynamics ideal --vehicles 40 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 40 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.695957 cells/s -> tuned 0.69986 cells/s (277 points, 831 runs, 152.946 s wall)
# 3 starts (--start-seed 1):
#   from delta_0 0, delta_block 10, delta_h 10, delta_s 10, replan_after 0.1 (0.695957) -> delta_0 0, delta_block 10, delta_h 10, delta_s 15, replan_after 0.15625 (0.69986, 3 passes)
#   from delta_0 0.888529, delta_block 8.57041, delta_h 19.7675, delta_s 36.91, replan_after 0.120267 (0.696258) -> delta_0 0.888529, delta_block 8.57041, delta_h 21.003, delta_s 36.91, replan_after 0.103355 (0.698251, 3 passes)
#   from delta_0 1.58799, delta_block 5.5173, delta_h 28.4691, delta_s 10.6605, replan_after 0.20728 (0.692685) -> delta_0 2.58049, delta_block 4.13798, delta_h 28.4691, delta_s 3.99769, replan_after 0.1 (0.698293, 3 passes)
planner:
  aha:
    delta_0: 0
    delta_block: 10
    delta_h: 10
    delta_s: 15
    replan_after: 0.15625
