grid: {size: 10}
vehicles: {count: 3}
faults:
  inactive_every: {missions: 5, duration: 20, at: sometimes}
