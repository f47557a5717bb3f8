# A tiny scenario for the sweep/tune/bench tests: 8x8 torus, a few vehicles, 20 s.
grid: {size: 8, wrap: true}
vehicles: {count: 6}
planner: {name: astar}
seed: 1
duration: 20
