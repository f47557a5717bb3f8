# The default scenario: 20x20 torus, 100 vehicles (density 0.25), 200 s simulated.
grid: {size: 20, wrap: true}
vehicles: {count: 100}
dynamics: box2d       # rigid bodies driven by forces (the default); ideal: the exact profile, faster
planner:
  name: aha
  # Hand-tuned on this scenario (ideal dynamics, seeds 1-3, one parameter at a time, then combined):
  # mean average speed 0.497 cells/s with the built-in defaults -> 0.549 with these.
  aha: {delta_h: 16, delta_s: 6, delta_block: 6, delta_0: 0.5, time_tol: 1.0, replan_after: 2}
  # The other planners keep their defaults (delta 6 for myopic, rba and fha); --planner picks one.
seed: 1
duration: 200
