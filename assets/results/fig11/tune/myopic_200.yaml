# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner myopic --params replan_after,delta --out assets/results/fig11/tune/myopic_200.yaml --seeds 3 --passes 10 --starts 2 --jobs 1 --dynamics ideal --vehicles 200 --duration 200 --set planner.congestion.enabled=false --quiet
# 20x20, 200 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.291593 cells/s -> tuned 0.297338 cells/s (69 points, 207 runs, 2183.86 s wall)
# 2 starts (--start-seed 1):
#   from delta 21, replan_after 0.1 (0.291593) -> delta 39.7031, replan_after 0.1 (0.297338, 3 passes)
#   from delta 41.5117, replan_after 0.120267 (0.289761) -> delta 59.6731, replan_after 0.1 (0.29658, 2 passes)
planner:
  myopic:
    delta: 39.7031
    replan_after: 0.1
