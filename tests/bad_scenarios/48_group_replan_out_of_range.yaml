grid: {size: 10}
vehicles: {count: 3}
planner:
  name: aha
  aha: {group_replan: 2}
