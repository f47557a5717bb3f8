grid: {size: 10}
vehicles: {count: 3}
faults:
  rogue:
    - vehicle: 0
      at: -1
      kind: stuck_throttle
