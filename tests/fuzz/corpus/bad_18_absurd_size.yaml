grid: {size: 1000000}
vehicles: {count: 3}
