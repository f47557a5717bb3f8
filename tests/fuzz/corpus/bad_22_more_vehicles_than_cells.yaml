grid: {size: 4}
vehicles: {count: 17}
