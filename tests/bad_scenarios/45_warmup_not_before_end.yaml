grid: {size: 10}
vehicles: {count: 3}
duration: 100
warmup: 100
