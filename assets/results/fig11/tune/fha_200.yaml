# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner fha --params replan_after,delta,horizon --out assets/results/fig11/tune/fha_200.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 200 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 200 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.307404 cells/s -> tuned 0.350388 cells/s (103 points, 309 runs, 666.124 s wall)
# 2 starts (--start-seed 1):
#   from delta 6, horizon 2.25, replan_after 0.1 (0.307404) -> delta 17.25, horizon 1.125, replan_after 0.1 (0.350388, 3 passes)
#   from delta 11.8605, horizon 8.30475, replan_after 0.120267 (0.303428) -> delta 20.0146, horizon 1.0381, replan_after 0.1 (0.350388, 2 passes)
planner:
  fha:
    delta: 17.25
    horizon: 1.125
    replan_after: 0.1
