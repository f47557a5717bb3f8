grid: {size: 10}
grid: {size: 12}
vehicles: {count: 3}
