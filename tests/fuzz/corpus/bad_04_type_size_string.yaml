grid: {size: ten}
vehicles: {count: 3}
