# Paper Table 2: the speed test. 50x50 torus, 625 vehicles (density 0.25), AHA, 200 s simulated.
# The figure of merit is realtime_factor in the run JSON (simulated time / wall time).
grid: {size: 50, wrap: true}
vehicles: {count: 625}
dynamics: ideal       # the planner's cost, not the physics', is measured; use --dynamics box2d for rigid bodies
planner:
  name: aha
  replan_after: 3
seed: 1
duration: 200
