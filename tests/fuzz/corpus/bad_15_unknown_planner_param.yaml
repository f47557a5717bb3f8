grid: {size: 10}
vehicles: {count: 3}
planner: {name: astar, delta_hh: 2}
