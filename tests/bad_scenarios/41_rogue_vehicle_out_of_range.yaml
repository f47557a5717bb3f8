grid: {size: 10}
vehicles: {count: 3}
faults:
  rogue:
    - {vehicle: 3, at: 5, kind: no_brakes}
