# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner fha --params replan_after,delta,horizon --out assets/results/fig11/tune/fha_160.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 160 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 160 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.396365 cells/s -> tuned 0.41526 cells/s (87 points, 261 runs, 281.438 s wall)
# 2 starts (--start-seed 1):
#   from delta 6, horizon 2.25, replan_after 0.1 (0.396365) -> delta 11.25, horizon 1.125, replan_after 0.1 (0.41526, 2 passes)
#   from delta 11.8605, horizon 8.30475, replan_after 0.120267 (0.37294) -> delta 47.4421, horizon 1.0381, replan_after 0.1 (0.414101, 2 passes)
planner:
  fha:
    delta: 11.25
    horizon: 1.125
    replan_after: 0.1
