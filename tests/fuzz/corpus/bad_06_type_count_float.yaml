grid: {size: 10}
vehicles: {count: 2.5}
