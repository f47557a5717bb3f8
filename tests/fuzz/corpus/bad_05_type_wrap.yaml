grid: {size: 10, wrap: maybe}
vehicles: {count: 3}
