grid: {size: 10}
vehicles:
  list:
    - {start: [1, 1], targets: [[2, 2], [3, -1]]}
