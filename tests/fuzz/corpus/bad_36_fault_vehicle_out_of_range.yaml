grid: {size: 10}
vehicles: {count: 3}
faults:
  failures: [{vehicle: 7, at: 1, duration: 2}]
