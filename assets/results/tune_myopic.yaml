# Tuned by: highways tune scenarios/paper/fig11_base.yaml --planner myopic --params replan_after,delta --out assets/results/tune_myopic.yaml --seeds 3 --passes 1 --refinements 2 --set planner.congestion.enabled=false
# 20x20, 100 vehicles, 200 s, dynamics ideal; score = mean avg_speed over seeds 1..3
# defaults 0.358745 cells/s -> tuned 0.432752 cells/s (15 points, 45 runs, 193.866 s wall)
planner:
  myopic:
    delta: 21
    replan_after: 0.1
