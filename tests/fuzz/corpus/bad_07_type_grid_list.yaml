grid: [10, 10]
vehicles: {count: 3}
