grid: {size: 10}
vehicles: {count: 3}
planner: {replan_after: 3}
