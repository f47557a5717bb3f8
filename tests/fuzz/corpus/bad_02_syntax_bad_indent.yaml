grid:
  size: 10
   wrap: true
vehicles: {count: 3}
