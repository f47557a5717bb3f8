# Paper Table 2: 50x50 torus, 625 vehicles (density 0.25), 200 s simulated; planner blocks as tuned for Fig. 11.
#   highways bench --scenario scenarios/paper/table2_bench.yaml --planners astar,myopic,rba,fha,aha --out out/bench
grid: {size: 50, wrap: true}
vehicles: {count: 625}
planner:
  name: aha
  congestion: {enabled: false}
seed: 1
duration: 200
