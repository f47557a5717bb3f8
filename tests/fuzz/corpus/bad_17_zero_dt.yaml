grid: {size: 10}
vehicles: {count: 3}
physics: {dt: 0}
