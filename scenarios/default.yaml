# The default scenario: 20x20 torus, 100 vehicles (density 0.25), 200 s simulated.
grid: {size: 20, wrap: true}
vehicles: {count: 100}
dynamics: box2d       # rigid bodies driven by forces (the default); ideal: the exact profile, faster
planner: {name: astar}
seed: 1
duration: 200
