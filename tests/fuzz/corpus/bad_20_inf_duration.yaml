grid: {size: 10}
vehicles: {count: 3}
duration: .inf
