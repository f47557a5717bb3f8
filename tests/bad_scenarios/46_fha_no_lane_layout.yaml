# A bounded floor with a one-cell pocket at [3, 3] (open only to [3, 2]): no one-way lane layout leads both into
# and out of it, so FHA cannot serve it (other planners can).
grid: {size: 7, wrap: false, obstacles: [[2, 3], [4, 3], [3, 4]]}
vehicles: {count: 3}
dynamics: ideal
planner: {name: fha}
