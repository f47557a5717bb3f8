grid: {size: 10}
vehicles:
  list:
    - {start: [10, 0]}
