grid: {size: -5}
vehicles: {count: 3}
