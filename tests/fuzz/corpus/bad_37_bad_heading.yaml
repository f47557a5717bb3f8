grid: {size: 10}
vehicles:
  list:
    - {start: [1, 1], heading: D}
