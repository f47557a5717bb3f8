grid: {size: 11}
vehicles: {count: 3}
planner: {name: fha}
