grid: {size: 20}
vehicles: {count: 1000000000}
