# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner fha --params replan_after,delta,horizon --out assets/results/fig11/tune/fha_120.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 120 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 120 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.469534 cells/s -> tuned 0.47756 cells/s (93 points, 279 runs, 183.211 s wall)
# 2 starts (--start-seed 1):
#   from delta 6, horizon 2.25, replan_after 0.1 (0.469534) -> delta 6.375, horizon 2.25, replan_after 0.1 (0.470865, 2 passes)
#   from delta 11.8605, horizon 8.30475, replan_after 0.120267 (0.43779) -> delta 10.1926, horizon 1.0381, replan_after 0.1 (0.47756, 3 passes)
planner:
  fha:
    delta: 10.1926
    horizon: 1.0381
    replan_after: 0.1
