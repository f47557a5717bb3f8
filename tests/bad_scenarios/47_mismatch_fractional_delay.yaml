grid: {size: 10}
vehicles: {count: 3}
physics:
  delay_steps: [0, 2.5]
