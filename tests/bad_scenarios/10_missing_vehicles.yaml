grid: {size: 10}
