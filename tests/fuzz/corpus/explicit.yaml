grid: {size: 12, wrap: false}
vehicles:
  list:
    - {start: [1, 2], heading: V, targets: [[3, 4]]}
planner: {name: aha, aha: {delta_h: 3}}
monitor: {stall_after: 5}
