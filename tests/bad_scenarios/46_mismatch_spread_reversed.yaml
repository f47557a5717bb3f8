grid: {size: 10}
vehicles: {count: 3}
physics:
  mass_scale: {spread: [2, 1]}
